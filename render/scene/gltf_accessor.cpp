#include "render/scene/gltf_accessor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "base/input_error.hpp"

namespace parallax {
namespace {

[[noreturn]] void fail(const std::string& source, int accessor, const std::string& problem) {
    throw InputError(source + ": /accessors/" + std::to_string(accessor) + ": " + problem);
}

size_t component_bytes(int type) {
    const int size = tinygltf::GetComponentSizeInBytes(uint32_t(type));
    return size > 0 ? size_t(size) : 0;
}

double read_component(const uint8_t* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
        default: return 0.0;
    }
}

// Reads `count` elements of `ncomp` components from a buffer view into out[first...].
void read_elements(const tinygltf::Model& model, int view_index, size_t offset, size_t count, size_t ncomp,
                   int ctype, size_t stride_override, std::vector<double>& out, const std::string& source,
                   int accessor) {
    if (view_index < 0 || size_t(view_index) >= model.bufferViews.size()) fail(source, accessor, "invalid bufferView");
    const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) fail(source, accessor, "invalid buffer");
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    const size_t csize = component_bytes(ctype);
    const size_t element = csize * ncomp;
    const size_t stride = stride_override ? stride_override : (view.byteStride ? view.byteStride : element);
    if (csize == 0 || count == 0) fail(source, accessor, "invalid accessor");
    const size_t last_end = offset + stride * (count - 1) + element;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset || last_end > view.byteLength) {
        fail(source, accessor, "data exceeds its buffer");
    }
    const uint8_t* base = data.data() + view.byteOffset + offset;
    out.resize(count * ncomp);
    for (size_t i = 0; i < count; ++i) {
        for (size_t c = 0; c < ncomp; ++c) out[i * ncomp + c] = read_component(base + i * stride + c * csize, ctype);
    }
}

size_t components_of(const tinygltf::Accessor& a) {
    const int n = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    return n > 0 ? size_t(n) : 0;
}

void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int index, std::vector<double>& values,
                  const std::string& source) {
    const size_t ncomp = components_of(a);
    const size_t n = size_t(a.sparse.count);
    std::vector<double> indices, replacements;
    read_elements(model, a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset), n, 1,
                  a.sparse.indices.componentType, 0, indices, source, index);
    read_elements(model, a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset), n, ncomp, a.componentType,
                  0, replacements, source, index);
    for (size_t i = 0; i < n; ++i) {
        if (indices[i] >= double(a.count)) fail(source, index, "sparse index " + std::to_string(size_t(indices[i])) + " is out of range");
        if (i > 0 && indices[i] <= indices[i - 1]) fail(source, index, "sparse indices are not strictly increasing");
        std::copy_n(replacements.begin() + long(i * ncomp), ncomp, values.begin() + long(size_t(indices[i]) * ncomp));
    }
}

void check_bounds(const tinygltf::Accessor& a, int index, const std::vector<double>& values, const std::string& source) {
    const size_t ncomp = components_of(a);
    const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    for (size_t c = 0; c < ncomp; ++c) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = c; i < values.size(); i += ncomp) {
            if (is_float && !std::isfinite(values[i])) fail(source, index, "contains a non-finite float");
            lo = std::min(lo, values[i]);
            hi = std::max(hi, values[i]);
        }
        // Declared bounds are decimal text, actual ones floats: compare at float precision.
        auto same = [&](double declared, double actual) {
            return is_float ? float(declared) == float(actual) || std::abs(declared - actual) <= 1e-6 * std::max(1.0, std::abs(actual))
                            : declared == actual;
        };
        if (c < a.minValues.size() && !same(a.minValues[c], lo)) {
            fail(source, index, "declared min " + std::to_string(a.minValues[c]) + " of component " + std::to_string(c) +
                                    " does not match the actual minimum " + std::to_string(lo));
        }
        if (c < a.maxValues.size() && !same(a.maxValues[c], hi)) {
            fail(source, index, "declared max " + std::to_string(a.maxValues[c]) + " of component " + std::to_string(c) +
                                    " does not match the actual maximum " + std::to_string(hi));
        }
    }
}

float normalise(double v, int ctype) {
    switch (ctype) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return float(std::max(v / 127.0, -1.0));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return float(v / 255.0);
        case TINYGLTF_COMPONENT_TYPE_SHORT: return float(std::max(v / 32767.0, -1.0));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return float(v / 65535.0);
        default: return float(v);
    }
}

}  // namespace

std::vector<double> read_accessor_raw(const tinygltf::Model& model, int index, const std::string& source) {
    if (index < 0 || size_t(index) >= model.accessors.size()) throw InputError(source + ": invalid accessor index " + std::to_string(index));
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    const size_t ncomp = components_of(a);
    if (ncomp == 0 || a.count == 0) fail(source, index, "invalid type or count");
    std::vector<double> values;
    if (a.bufferView >= 0) {
        read_elements(model, a.bufferView, a.byteOffset, a.count, ncomp, a.componentType, 0, values, source, index);
    } else {
        values.assign(a.count * ncomp, 0.0);  // no bufferView: zeros, then sparse substitution
    }
    if (a.sparse.isSparse) apply_sparse(model, a, index, values, source);
    return values;
}

std::vector<float> read_accessor_floats(const tinygltf::Model& model, int index, const std::string& source) {
    const std::vector<double> raw = read_accessor_raw(model, index, source);
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    std::vector<float> out(raw.size());
    for (size_t i = 0; i < raw.size(); ++i) out[i] = a.normalized ? normalise(raw[i], a.componentType) : float(raw[i]);
    return out;
}

void check_accessor_data(const tinygltf::Model& model, const std::string& source) {
    for (size_t i = 0; i < model.accessors.size(); ++i) {
        const tinygltf::Accessor& a = model.accessors[i];
        const std::vector<double> values = read_accessor_raw(model, int(i), source);
        // Bounds of normalised accessors are in normalised units; the validator's own
        // rounding rules for them are not worth reproducing for a renderer.
        if (!a.normalized) check_bounds(a, int(i), values, source);
    }
}

}  // namespace parallax
