#include <normgen/ref/cordic.hpp>

#include <quadmath.h>

#include <map>
#include <stdexcept>
#include <utility>
#include <string>

namespace normgen::ref::cordic {

Table make_table(int frac_bits, int iterations) {
    if (frac_bits < 4 || frac_bits > max_frac_bits)
        throw std::invalid_argument("CORDIC fraction bits must be in [4, " + std::to_string(max_frac_bits) + "], got " +
                                    std::to_string(frac_bits));
    if (iterations < 2 || iterations > 126) throw std::invalid_argument("CORDIC iterations must be in [2, 126]");
    Table t;
    t.frac_bits = frac_bits;
    t.iterations = iterations;
    const __float128 one = 1, scale = ldexpq(one, frac_bits);
    __float128 gain = 1;
    for (int i = 0; i < iterations; ++i) {
        t.atan.push_back(static_cast<wide_t>(roundq(atanq(ldexpq(one, -i)) * scale)));
        gain *= sqrtq(1 + ldexpq(one, -2 * i));
    }
    t.gain = static_cast<long double>(gain);
    t.inverse_gain = static_cast<wide_t>(roundq(scale / gain));
    // Convergence: alpha_i <= sum_{j>i} alpha_j + alpha_{N-1}, so |z_N| <= alpha_{N-1} in rotation.
    wide_t tail = t.atan.back();
    for (int i = iterations - 1; i >= 0; --i) {
        if (t.atan[i] > tail)
            throw std::logic_error("CORDIC table does not converge at F=" + std::to_string(frac_bits));
        tail += t.atan[i];
    }
    return t;
}

const Table& cached_table(int frac_bits, int iterations) {
    thread_local std::map<std::pair<int, int>, Table> tables;
    const auto key = std::make_pair(frac_bits, iterations);
    auto it = tables.find(key);
    if (it == tables.end()) it = tables.emplace(key, make_table(frac_bits, iterations)).first;
    return it->second;
}

Pair rotate(Pair v, wide_t z, const Table& table) {
    for (int i = 0; i < table.iterations; ++i) {
        const wide_t dx = v.y >> i, dy = v.x >> i;
        if (z >= 0) {
            v = {v.x - dx, v.y + dy};
            z -= table.atan[i];
        } else {
            v = {v.x + dx, v.y - dy};
            z += table.atan[i];
        }
    }
    return v;
}

Vectored vectorize(Pair v, const Table& table) {
    wide_t z = 0;
    for (int i = 0; i < table.iterations; ++i) {
        const wide_t dx = v.y >> i, dy = v.x >> i;
        if (v.y >= 0) {
            v = {v.x + dx, v.y - dy};
            z += table.atan[i];
        } else {
            v = {v.x - dx, v.y + dy};
            z -= table.atan[i];
        }
    }
    return {v.x, z};
}

}  // namespace normgen::ref::cordic
