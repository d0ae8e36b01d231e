// The area-rate fronts of the certified configurations (docs/exploration.md, "Area against rate"):
//   certified_front FORMS PIXELS TARGET_SHADE8 THREADS
// For each form and n, every candidate `normgen widths` prices (W, C in 6..48, both roundings and
// carry-ins where the form uses them) whose proven bound over spans 3..n, psi 0..179.9, meets the
// target: one CSV row each, fastest first, on_front 1 where no other such candidate is both as
// fast and cheaper.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <normgen/explore/depth_model.hpp>
#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/explore/width_chooser.hpp>

int main(int argc, char** argv) {
    namespace explore = normgen::explore;
    if (argc != 5) {
        std::cerr << "certified_front: usage: certified_front FORMS PIXELS TARGET_SHADE8 THREADS\n";
        return 2;
    }
    try {
        const auto forms = explore::parse_forms(argv[1]);
        const auto pixels = explore::parse_int_list(argv[2], "PIXELS", 3, 16384);
        const explore::WidthTarget target{std::atof(argv[3]), std::nullopt};
        const int threads = std::atoi(argv[4]);
        std::printf(
            "form,pixels,width,cos_width,rounding,carry_in,total_cost_ge,depth_levels,normals_per_s,bound_shade8_lsb,on_front\n");
        for (const auto& form : forms)
            for (const long long n : pixels) {
                const auto all = explore::candidates(*form, {3, n, {0, 179.9}, 0.5}, true, threads);
                double cheapest_so_far = 0;
                bool any = false;
                for (const explore::Candidate& k : explore::ordered_for(all, explore::Objective::rate)) {
                    if (!k.bound || !target.met_by(*k.bound)) continue;
                    const bool on_front = !any || k.total_cost_ge < cheapest_so_far;
                    if (on_front) cheapest_so_far = k.total_cost_ge;
                    any = true;
                    const explore::Throughput t = explore::throughput(k.cost);
                    std::printf("%s,%lld,%d,%d,%s,%d,%.1f,%.3f,%.6g,%.6g,%d\n", form->name().c_str(), n, k.arith.width,
                                k.arith.cos_width, normgen::ref::to_string(k.arith.rounding).c_str(), k.arith.carry_in,
                                k.total_cost_ge, t.depth_levels, t.normals_per_s, k.bound->shade8(), on_front ? 1 : 0);
                }
            }
    } catch (const std::exception& e) {
        std::cerr << "certified_front: " << e.what() << '\n';
        return 2;
    }
    return 0;
}
