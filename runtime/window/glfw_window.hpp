#pragma once
// The window of `parallax view`: GLFW set-up and tear-down as objects, a Vulkan surface,
// and the input the view needs (Esc closes, left-drag looks around). No global state: the
// callbacks find their window through the GLFW user pointer.
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace parallax {

// glfwInit / glfwTerminate. Throws std::runtime_error when there is no display (no X
// server, DISPLAY unset) or GLFW finds no Vulkan loader.
class GlfwSession {
public:
    GlfwSession();
    ~GlfwSession();
    GlfwSession(const GlfwSession&) = delete;
    GlfwSession& operator=(const GlfwSession&) = delete;

    // What a Vulkan instance needs to make window surfaces.
    std::vector<const char*> required_instance_extensions() const;
    // The primary monitor's refresh rate and size; 0 when it reports none.
    int monitor_refresh_hz() const;
    VkExtent2D monitor_size() const;
};

// Accumulated mouse look: radians of yaw (left +) and pitch (up +) from left-button drags.
struct MouseLook {
    double yaw_rad = 0.0;
    double pitch_rad = 0.0;
};

class ViewWindow {
public:
    ViewWindow(const GlfwSession& glfw, VkExtent2D size, const std::string& title);
    ~ViewWindow();
    ViewWindow(const ViewWindow&) = delete;
    ViewWindow& operator=(const ViewWindow&) = delete;

    // The caller owns the surface and destroys it before the instance.
    VkSurfaceKHR create_surface(VkInstance instance) const;
    VkExtent2D framebuffer_size() const;
    void poll_events();
    bool should_close() const;
    const MouseLook& mouse_look() const { return look_; }

private:
    void on_key(int key, int action);
    void on_button(int button, int action);
    void on_cursor(double x, double y);

    GLFWwindow* window_ = nullptr;
    MouseLook look_;
    bool dragging_ = false;
    double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace parallax
