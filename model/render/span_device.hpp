#pragma once
// One span through the device: its end normals go through the external unit's line set-up and
// the chosen form's arithmetic (explore::Form, the reference arithmetic of `normgen sweep`), and
// come back decoded, unnormalised, as the shader would receive them.
#include <memory>
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::render {

struct SpanNormals {
    std::vector<ref::Vec3> exact;   // slerp of the end normals at each pixel (what the device is meant to give)
    std::vector<ref::Vec3> device;  // the form's W-bit normals, decoded
};

// Where the rasteriser gets each span's normals: the reference arithmetic (SpanDevice) or, in
// the command line, the SystemC models.
class SpanSource {
public:
    virtual ~SpanSource() = default;
    // The n >= 1 normals from unit na (first pixel) to unit nb (last pixel), not nearly antiparallel.
    virtual void run(ref::Vec3 na, ref::Vec3 nb, long long n, SpanNormals& out) const = 0;
};

class SpanDevice : public SpanSource {
public:
    SpanDevice(std::unique_ptr<explore::Form> form, const ref::ArithConfig& arith);

    // A span of n < 3 pixels has no recurrence step (the device emits N(2) onwards): its pixels
    // are the W-bit set-up normals the external unit would load.
    void run(ref::Vec3 na, ref::Vec3 nb, long long n, SpanNormals& out) const override;

    const explore::Form& form() const { return *form_; }

private:
    std::unique_ptr<explore::Form> form_;
    ref::ArithConfig arith_;
};

}  // namespace normgen::render
