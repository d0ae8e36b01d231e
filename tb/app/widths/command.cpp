// `normgen widths`: which W and C for a device drawing spans of up to n pixels at a target
// accuracy (docs/error-bound.md, docs/exploration.md "Certified widths"). For each form, n and
// target: the cheapest configuration whose proven bound meets the target (certified) and the
// cheapest the adversarial search cannot break (unbroken). Its options: app/widths/request.
#include <iostream>

#include "app/widths/session.hpp"

namespace normgen::cli {

int command_widths(const Args& args) {
    Command c("normgen widths",
              "For each form, pixel count n and target: the cheapest configuration (datapath and set-up unit)\n"
              "whose proven error bound meets the target on every span of --min-pixels..n pixels (kind\n"
              "certified) and the cheapest one the adversarial search cannot break (kind unbroken). A table\n"
              "on standard output; one CSV row per (form, pixels, target, kind) with --csv; columns:\n"
              "docs/exploration.md.");
    tb::WidthsOptions o;
    add_widths_query_options(c, o);
    add_widths_output_options(c, o);
    return c.run(args, [&] {
        tb::widths_session(tb::widths_request(o, command_text("normgen widths", args)), std::cout);
        return 0;
    });
}

}  // namespace normgen::cli
