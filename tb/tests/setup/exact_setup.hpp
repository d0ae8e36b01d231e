#pragma once
// The exact slerp set-up of a line in binary128, for measuring the set-up unit's codes: psi, phi
// and N(t) from the unit inputs with 113-bit arithmetic, so the reference rounds correctly.
#include <quadmath.h>

#include <array>

#include <normgen/ref/vec3.hpp>

namespace normgen::test {

struct ExactSetup {
    std::array<__float128, 3> a{}, b{};
    __float128 psi = 0, phi = 0;
    long long pixels = 0;

    ExactSetup(ref::Vec3 na, ref::Vec3 nb, long long n) : pixels(n) {
        __float128 s2 = 0, d2 = 0;
        for (int i = 0; i < 3; ++i) {
            a[i] = ref::component(na, i);
            b[i] = ref::component(nb, i);
            s2 += (b[i] + a[i]) * (b[i] + a[i]);
            d2 += (b[i] - a[i]) * (b[i] - a[i]);
        }
        psi = 2 * atan2q(sqrtq(d2), sqrtq(s2));
        phi = psi / (n - 1);
    }
    __float128 normal(long long t, int i) const {
        if (psi == 0) return a[i];
        const __float128 u = t * phi;
        return (sinq(psi - u) * a[i] + sinq(u) * b[i]) / sinq(psi);
    }
    __float128 cos_phi() const { return cosq(phi); }
    __float128 k() const { return 4 * sinq(phi / 2) * sinq(phi / 2); }
};

// |code - value 2^frac_bits| in LSB.
inline double lsb_error(long long code, __float128 value, int frac_bits) {
    return static_cast<double>(fabsq(static_cast<__float128>(code) - ldexpq(value, frac_bits)));
}

}  // namespace normgen::test
