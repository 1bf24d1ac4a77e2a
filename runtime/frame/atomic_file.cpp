#include "runtime/frame/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

#include "runtime/input_error.hpp"

namespace parallax {

void write_file_atomic(const std::filesystem::path& path, std::string_view bytes) {
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path.string() + ": cannot create file");
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) {
            out.close();
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw std::runtime_error(path.string() + ": write failed");
        }
    }
    std::error_code error;
    std::filesystem::rename(tmp, path, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw std::runtime_error(path.string() + ": rename failed: " + error.message());
    }
}

}  // namespace parallax
