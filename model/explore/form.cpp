#include <normgen/explore/form.hpp>

#include <normgen/ref/setup_unit.hpp>

namespace normgen::explore {

ref::LineSetup patent_setup(ref::Vec3 na, ref::Vec3 nb, long long pixels, const ref::ArithConfig& arith) {
    DeviceConfig config = DeviceConfig::preset("corrected");
    config.arith = arith;
    config.counter_width = ref::max_counter_width;  // the sweep measures arithmetic, not counter 14
    return ref::setup_line(na, nb, pixels, config);
}

ref::LineSetup patent_setup(const ref::LineSetup& line, const ref::ArithConfig& arith) {
    ref::LineSetup s = patent_setup(line.na, line.nb, line.pixels, arith);
    if (line.device_guard_bits != ref::setup_exact) {
        DeviceConfig config = DeviceConfig::preset("corrected");
        config.arith = arith;
        config.counter_width = ref::max_counter_width;
        ref::load_from_setup_unit(s, config, line.device_guard_bits);
    }
    return s;
}

std::array<ref::code_t, 3> reload_normal(const LineInput& line, long long t, const ref::ArithConfig& arith) {
    if (line.setup.device_guard_bits == ref::setup_exact) return quantize_normal(line.ideal.vec(t), arith);
    return ref::setup_unit_for(line.setup, arith, ref::max_counter_width, line.setup.device_guard_bits)
        .normal(t, arith.frac_bits(), arith.min_code(), arith.max_code());
}

// N(0), N(1) on W bits and register 13's cos phi on C, for every span the domain holds.
SetupNeeds recurrence_setup_needs(const Form& form, const ref::ArithConfig& arith, const BoundDomain& domain) {
    SetupNeeds needs;
    needs.state_bits = arith.width;
    needs.coef_bits = form.uses_cos_width() ? arith.cos_width : arith.width;
    needs.pixels = domain.pixels;
    needs.error_lsb = domain.setup_error_lsb;
    needs.psi_max_rad = domain.psi.hi_deg * 3.14159265358979323846 / 180;
    return needs;
}

std::optional<SetupNeeds> Form::setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const {
    return recurrence_setup_needs(*this, arith, domain);
}

std::array<ref::code_t, 3> quantize_normal(ref::Vec3 v, const ref::ArithConfig& arith) {
    std::array<ref::code_t, 3> code{};
    for (int i = 0; i < 3; ++i)
        code[i] = ref::quantize(ref::component(v, i), arith.frac_bits(), arith.min_code(), arith.max_code());
    return code;
}

}  // namespace normgen::explore
