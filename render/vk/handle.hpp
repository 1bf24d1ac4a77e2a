#pragma once
// Move-only owner of one Vulkan handle. The deleter knows its device, so objects can be
// plain members and are destroyed in reverse declaration order.
#include <functional>
#include <utility>

namespace parallax::vk {

template <typename T>
class Handle {
public:
    Handle() = default;
    Handle(T handle, std::function<void(T)> destroy) : handle_(handle), destroy_(std::move(destroy)) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& other) noexcept { *this = std::move(other); }
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            handle_ = std::exchange(other.handle_, T{});
            destroy_ = std::move(other.destroy_);
        }
        return *this;
    }
    ~Handle() { reset(); }

    void reset() {
        if (handle_ && destroy_) destroy_(handle_);
        handle_ = T{};
    }
    T get() const { return handle_; }
    operator T() const { return handle_; }  // NOLINT: handles read like the raw type
    explicit operator bool() const { return handle_ != T{}; }

private:
    T handle_{};
    std::function<void(T)> destroy_;
};

}  // namespace parallax::vk
