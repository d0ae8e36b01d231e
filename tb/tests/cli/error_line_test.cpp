// A command tells a model's FieldError in its options: every kind of bad input the layers below
// tb/app report by field (forms, objective, shard, setup, surface, vcd, coverage) comes out of
// cli::Command::told with the name of the option declared to fill that field where the field's was.
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/ideal_line.hpp>
#include <normgen/explore/sweep.hpp>
#include <normgen/explore/sweep_shard.hpp>
#include <normgen/explore/width_chooser.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/render/scene.hpp>
#include "app/common/command_line.hpp"
#include "coverage/output.hpp"
#include "sim/testbench.hpp"

using namespace normgen;

namespace {
// The FieldError `f` throws, as the model wrote it and as the error line tells it.
struct Told {
    std::vector<std::string> fields;
    std::string model, line;
};

// A command declaring `option` (filling the field of its name) tells it.
Told told(const std::function<void()>& f, const std::string& option) {
    cli::Command command("normgen test", "");
    std::optional<std::string> slot;
    command.add(cli::TextOption{option, "X", ""}, slot);
    try {
        f();
    } catch (const FieldError& e) {
        return {e.fields(), e.what(), command.told(e)};
    } catch (const InputError& e) {
        ADD_FAILURE() << "an InputError without fields: " << e.what();
    }
    ADD_FAILURE() << "nothing thrown";
    return {};
}

// `f` throws a FieldError naming `field`, its text `rest` after the field's name, and the error
// line reads `--option` + `rest`, nothing else changed.
void expect_told(const std::function<void()>& f, const std::string& field, const std::string& option,
                 const std::string& rest) {
    const Told t = told(f, option);
    ASSERT_FALSE(t.fields.empty()) << rest;
    EXPECT_EQ(t.fields.front(), field);
    EXPECT_EQ(t.model, field + rest);
    EXPECT_EQ(t.line, option + rest);
}
}  // namespace

TEST(ErrorLine, FormsErrorsOfEveryKindAreToldAsTheOption) {
    const auto forms = [](const std::string& list) { return [list] { explore::parse_forms(list); }; };
    expect_told(forms("nope"), "forms", "--forms", ": unknown form 'nope' (one of " + explore::form_names_help + ")");
    expect_told(forms("restart"), "forms", "--forms", ": restart needs period K, e.g. restart:16");
    expect_told(forms("deering:100"), "forms", "--forms", ": the deering table size must be a power of two, got 100");
    expect_told(forms("restart:16,17"), "forms", "--forms",
                ": unknown form '17' (one of " + explore::form_names_help + ")");
    expect_told(forms("patent,,lyon"), "forms", "--forms", " has an empty item in 'patent,,lyon'");
    expect_told(forms("lyon,lyon"), "forms", "--forms", " lists lyon twice");
    // A composite name of the parameter ("forms restart:period K") passed to the list parser.
    expect_told(forms("restart:x"), "forms", "--forms",
                " restart:period K must list integers in [3, 1048576], got 'x'");
    expect_told(forms("restart:2"), "forms", "--forms", " restart:period K must list integers in [3, 1048576], got 2");
    expect_told([] { explore::make_form("restart:4,5"); }, "forms", "--forms",
                ": restart takes one period K, got 'restart:4,5'");
}

TEST(ErrorLine, AFormOfItsOwnOptionKeepsThatOptionsName) {
    // render's --form: the command layer names the option, so the message is no FieldError.
    try {
        explore::make_form("nope", "--form");
        FAIL() << "nothing thrown";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "--form: unknown form 'nope' (one of " + explore::form_names_help + ")");
    }
}

TEST(ErrorLine, ObjectiveShardAndSurfaceAreToldAsTheirOptions) {
    expect_told([] { explore::parse_objective("speed"); }, "objective", "--objective",
                ": 'speed' is not one of area, rate, area-per-rate");
    expect_told([] { explore::parse_shard("3/2"); }, "shard", "--shard",
                " must be K/N with integers 1 <= K <= N <= 10000000, got '3/2'");
    expect_told([] { render::make_scene("cube"); }, "surface", "--surface",
                " must be one of " + std::string(render::surface_names_help) + ", got 'cube'");
}

TEST(ErrorLine, AShardOfTooManyPointsIsToldAsTheOption) {
    explore::SweepGrid grid;
    grid.forms = explore::parse_forms("patent,reinsch,slerp");
    grid.widths = {12, 16};
    grid.cos_widths = {14};
    grid.pixels = {9, 23, 40};
    grid.random_pairs = 1000000;  // counted, never built
    const Told t = told([&] { explore::plan_shard(grid, explore::make_form_points(grid), {2, 2}); }, "--shard");
    EXPECT_EQ(t.model.rfind("shard 2/2 has ", 0), 0U) << t.model;
    EXPECT_EQ(t.line, "--" + t.model);
}

TEST(ErrorLine, TheSetupDeviceOfALookaheadFormIsToldAsTheOptionTwice) {
    const auto lookahead = explore::make_form("lookahead:2");
    explore::LinePoint line;
    line.pixels = 16;
    line.na = {1, 0, 0};
    line.nb = {0, 1, 0};
    ref::LineSetup setup = explore::line_setup(line);
    setup.device_guard_bits = 3;  // the device's set-up unit, not the exact one
    const explore::IdealLine ideal(setup);
    const Told t =
        told([&] { explore::run_point({setup, ideal}, {lookahead.get(), ref::ArithConfig{}}, 0.5, false); }, "--setup");
    EXPECT_EQ(t.line,
              "--setup device: lookahead:2 has no model of a set-up unit that computes cos(K phi); use --setup exact");
    EXPECT_EQ(t.model.find("--"), std::string::npos) << t.model;
}

TEST(ErrorLine, CoverageFileErrorsAreToldAsTheOption) {
    expect_told([] { coverage::CommandCoverage(std::string()); }, "coverage", "--coverage", ": the file name is empty");
    const coverage::CommandCoverage unwritable(std::string("/nonexistent-dir/c.xml"));
    const Told t = told([&] { unwritable.finish(0); }, "--coverage");
    EXPECT_EQ(t.line, "--coverage: cannot write '/nonexistent-dir/c.xml': No such file or directory");
}

TEST(ErrorLine, AnUnwritableVcdIsToldAsTheOption) {
    tb::TestbenchOptions options;
    options.vcd_path = "/nonexistent-dir/l.vcd";
    expect_told([&] { tb::Testbench bench("tb", options); }, "vcd", "--vcd",
                ": cannot write '/nonexistent-dir/l.vcd': No such file or directory");
}
