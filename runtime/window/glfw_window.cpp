#include "runtime/window/glfw_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "render/vk/check.hpp"

namespace parallax {
namespace {

// Radians of look per pixel of drag: a window's width is about one turn of the head.
constexpr double kRadiansPerPixel = 0.005;
constexpr double kMaxPitchRad = 1.45;  // just short of straight up/down

ViewWindow& owner(GLFWwindow* window) { return *static_cast<ViewWindow*>(glfwGetWindowUserPointer(window)); }

}  // namespace

GlfwSession::GlfwSession() {
    if (glfwInit() != GLFW_TRUE) {
        const char* why = nullptr;
        glfwGetError(&why);
        throw std::runtime_error(std::string("no window system: glfwInit failed") + (why ? std::string(": ") + why : ""));
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        glfwTerminate();
        throw std::runtime_error("GLFW finds no Vulkan loader with surface support");
    }
}

GlfwSession::~GlfwSession() { glfwTerminate(); }

std::vector<const char*> GlfwSession::required_instance_extensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw std::runtime_error("GLFW: no Vulkan surface extensions for this window system");
    return {names, names + count};
}

int GlfwSession::monitor_refresh_hz() const {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    return mode ? std::max(mode->refreshRate, 0) : 0;
}

VkExtent2D GlfwSession::monitor_size() const {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return {0, 0};
    return {uint32_t(std::max(mode->width, 0)), uint32_t(std::max(mode->height, 0))};
}

ViewWindow::ViewWindow(const GlfwSession&, VkExtent2D size, const std::string& title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws, not OpenGL
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);    // the panel layout is fixed; see docs
    window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
    if (!window_) throw std::runtime_error("glfwCreateWindow failed");
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) { owner(w).on_key(key, action); });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) { owner(w).on_button(button, action); });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { owner(w).on_cursor(x, y); });
}

ViewWindow::~ViewWindow() { glfwDestroyWindow(window_); }

VkSurfaceKHR ViewWindow::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    PX_VK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

VkExtent2D ViewWindow::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

void ViewWindow::poll_events() { glfwPollEvents(); }

bool ViewWindow::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void ViewWindow::on_key(int key, int action) {
    if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void ViewWindow::on_button(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    dragging_ = action == GLFW_PRESS;
    if (dragging_) glfwGetCursorPos(window_, &last_x_, &last_y_);
}

void ViewWindow::on_cursor(double x, double y) {
    if (dragging_) {
        // Dragging right turns the head right (negative yaw about +Y), dragging up looks up.
        look_.yaw_rad -= (x - last_x_) * kRadiansPerPixel;
        look_.pitch_rad = std::clamp(look_.pitch_rad - (y - last_y_) * kRadiansPerPixel, -kMaxPitchRad, kMaxPitchRad);
    }
    last_x_ = x;
    last_y_ = y;
}

}  // namespace parallax
