#include "bench/scalar_limit.hpp"

namespace normgen::bench {

namespace {
template <bool Digest>
PlainPass run(const std::vector<PlainLine>& lines, const PlainFormat& f) {
    const int cut = f.cos_width - 1, shift = 64 - f.width;
    const std::int64_t round = f.nearest ? std::int64_t{1} << (cut - 1) : 0;
    const std::uint64_t offset = static_cast<std::uint64_t>(std::int64_t{f.carry_in} - 1);
    PlainPass out;
    std::uint64_t digest = 14695981039346656037ULL;
    for (const PlainLine& line : lines) {
        std::int64_t px = line.n0[0], py = line.n0[1], pz = line.n0[2];
        std::int64_t cx = line.n1[0], cy = line.n1[1], cz = line.n1[2];
        const std::int64_t c = line.cos_code;
        // N(t+1) = floor((2 cos N(t) + r) / 2^cut) - N(t-1) - 1 + cin, modulo 2^W, sign-extended.
        const auto next = [&](std::int64_t p, std::int64_t n) {
            const auto v =
                static_cast<std::uint64_t>((c * (n * 2) + round) >> cut) - static_cast<std::uint64_t>(p) + offset;
            return static_cast<std::int64_t>(v << shift) >> shift;
        };
        for (long long k = line.strobes; k > 0; --k) {
            const std::int64_t nx = next(px, cx), ny = next(py, cy), nz = next(pz, cz);
            out.checksum = fold_codes(out.checksum, nx, ny, nz);
            if constexpr (Digest)
                for (std::int64_t v : {nx, ny, nz})
                    digest = (digest ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
            px = cx, py = cy, pz = cz;
            cx = nx, cy = ny, cz = nz;
        }
        out.normals += line.strobes;
    }
    out.digest = Digest ? digest : 0;
    return out;
}
}  // namespace

PlainPass plain_pass(const std::vector<PlainLine>& lines, const PlainFormat& format, bool with_digest) {
    return with_digest ? run<true>(lines, format) : run<false>(lines, format);
}

}  // namespace normgen::bench
