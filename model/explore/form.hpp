#pragma once
// A way of producing the normals of one line in W-bit fixed point: the patent's recurrence,
// a better-conditioned variant, or a prior-art method. Each form says which grid axes it uses,
// what it costs in hardware, and computes a line into a LineMetrics.
#include <optional>
#include <string>

#include <normgen/ref/device_config.hpp>
#include <normgen/explore/error_bound.hpp>
#include <normgen/explore/ideal_line.hpp>
#include <normgen/explore/line_metrics.hpp>
#include <normgen/ref/line_setup.hpp>
#include <normgen/explore/setup_needs.hpp>

namespace normgen::explore {

// Hardware cost of one configuration, at algorithm level (docs/exploration.md, "Cost model").
struct Cost {
    int multipliers = 0;
    int adders = 0;              // adders and subtractors, one per W-bit-ish carry chain
    long long multiplier_cells = 0;  // sum over multipliers of a x b (array multiplier: one cell per bit pair)
    long long adder_bits = 0;        // sum over adders of their widths (one full adder per bit)
    long long shifter_mux_bits = 0;  // 2:1 multiplexers of variable shifters
    long long register_bits = 0; // state registers of the datapath (not the pixel counter, common to all)
    long long table_bits = 0;    // lookup-table memory
    double cycles_per_normal = 1;
    int pipeline_stages = 0;     // arithmetic blocks on the longest register-to-output path
    long long setup_normals = 0; // normals per line the external unit computes exactly
    double setup_extra_ge = 0;   // the external unit's cost beyond the one per line every form needs
    double depth_levels = 0;     // gate levels of the longest register-to-register path (depth_model.hpp)
};

// The line as the external unit knows it: unit end normals and the ideal slerp.
struct LineInput {
    ref::LineSetup setup;  // double-precision set-up (its codes are for whatever config built it)
    const IdealLine& ideal;
};

class Form {
public:
    virtual ~Form() = default;
    virtual std::string name() const = 0;       // as given to --forms, e.g. "restart:16"
    virtual bool uses_cos_width() const = 0;    // the C axis sets one of its registers
    virtual bool uses_carry_in() const { return false; }  // the patent's adders' carry-in axis
    virtual bool uses_rounding() const { return true; }
    virtual Cost cost(const ref::ArithConfig& arith, long long pixels) const = 0;
    // A proven upper bound on the error of every line of the domain (docs/error-bound.md);
    // nullopt where the form has none.
    virtual std::optional<ErrorBound> error_bound(const ref::ArithConfig& arith, const BoundDomain& domain) const {
        (void)arith, (void)domain;
        return std::nullopt;
    }
    // What its external unit must deliver for a device drawing the domain's spans; nullopt where
    // the unit only passes N_A and N_B through (the forms that interpolate linearly).
    virtual std::optional<SetupNeeds> setup_needs(const ref::ArithConfig& arith, const BoundDomain& domain) const;
    // What the bound assumes of the external unit beyond its proven model (empty: nothing); the
    // widths rows say it in their note.
    virtual std::string setup_assumption() const { return ""; }
    // Register 13 holds cos(multiple phi) (lookahead:K: K); the search aims at its code boundaries.
    virtual int coefficient_angle_multiple() const { return 1; }
    // Every pixel t = 0 .. n-1 of the line into `metrics`, in order.
    virtual void run(const LineInput& line, const ref::ArithConfig& arith, LineMetrics& metrics) const = 0;
};

// Form::setup_needs of a form whose unit loads N(0), N(1) and register 13: the base an override
// adjusts (more normals per line, a coefficient k), a value rather than an optional.
SetupNeeds recurrence_setup_needs(const Form& form, const ref::ArithConfig& arith, const BoundDomain& domain);

// The patent's set-up (pins 16-23) for `arith`: codes of N(0), N(1) and cos phi, by
// ref::setup_line with a counter wide enough for any line the sweep takes.
ref::LineSetup patent_setup(ref::Vec3 na, ref::Vec3 nb, long long pixels, const ref::ArithConfig& arith);
// With line.device_guard_bits >= 0 (or ref::setup_auto_guard_bits), the codes are the set-up
// unit's (--setup device, docs/setup-unit.md).
ref::LineSetup patent_setup(const ref::LineSetup& line, const ref::ArithConfig& arith);

// Restart's reload N(t): the nearest codes of the ideal normal, or the set-up unit's.
std::array<ref::code_t, 3> reload_normal(const LineInput& line, long long t, const ref::ArithConfig& arith);

// Nearest W-bit codes of a real normal, saturated, as the external unit loads them.
std::array<ref::code_t, 3> quantize_normal(ref::Vec3 v, const ref::ArithConfig& arith);

}  // namespace normgen::explore
