// The option declarations and cli::Command: help rendered from a declaration, values checked and
// read in decimal as the command line is parsed, bounds set by other options, defaults, and a
// model's FieldError told as the option declared to fill its field.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app/common/command_line.hpp"
#include "app/common/device_options.hpp"
#include "app/common/device_request.hpp"
#include <normgen/ref/input_error.hpp>

namespace {
using namespace normgen;
using cli::Args;

const cli::IntegerOption count{"--count", "K", "things counted", 1, 100, 10};
const cli::NumberOption share{"--share", "F", "share of lines", 0, 1, tb::Lower::closed, 0.25};
const cli::TextOption name{"--name", "TEXT", "what it is called", "plain"};

std::string error_of(cli::Command& c, const Args& args) {
    try {
        c.parse(args);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(OptionDeclaration, TheHelpLineShowsTheRangeAndTheDefaultOfTheDeclaration) {
    EXPECT_EQ(count.help_text(), "things counted, 1..100 (default 10)");
    EXPECT_EQ(share.help_text(), "share of lines, [0, 1] (default 0.25)");
    EXPECT_EQ(name.help_text(), "what it is called (default plain)");
    const cli::IntegerOption no_default{"--k", "K", "k", 2, 3, std::nullopt};
    EXPECT_EQ(no_default.help_text(), "k, 2..3");
    EXPECT_EQ(cli::width_option.help_text(), "normal registers and adders, bits, " + std::to_string(ref::min_width) +
                                                 ".." + std::to_string(ref::max_width) + " (default " +
                                                 std::to_string(DeviceConfig().arith.width) + ")");
}

TEST(OptionDeclaration, AValueNotGivenIsTheDefaultAndAMissingDefaultIsTheRequestsMistake) {
    EXPECT_EQ(count.read(std::nullopt), 10);
    EXPECT_EQ(count.read(42LL), 42);
    EXPECT_EQ(name.read(std::nullopt), "plain");
    const cli::TextOption no_default{"--file", "FILE", "a file"};
    EXPECT_THROW(no_default.read(std::nullopt), std::logic_error);
}

TEST(OptionDeclaration, ABoundFromOtherOptionsIsToldWithWhereItComesFrom) {
    EXPECT_EQ(count.read(7LL, 8, "the line has 9 strobes"), 7);
    try {
        count.read(9LL, 8, "the line has 9 strobes");
        FAIL() << "9 is above the bound 8";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--count must be an integer in [1, 8], got 9 (the line has 9 strobes)");
    }
}

TEST(Command, IntegersAreReadInDecimalAsTheyAreChecked) {
    cli::Command c("normgen test", "");
    std::optional<long long> value;
    c.add(count, value);
    c.parse({"--count", "010"});  // CLI11 alone reads a leading 0 as octal: 8
    EXPECT_EQ(value, 10);
}

TEST(Command, AValueOutsideTheDeclaredRangeIsRefusedAsTheCommandLineIsParsed) {
    cli::Command c("normgen test", "");
    std::optional<long long> value;
    std::optional<double> fraction;
    c.add(count, value);
    c.add(share, fraction);
    EXPECT_EQ(error_of(c, {"--count", "101"}), "--count must be an integer in [1, 100], got 101");
    EXPECT_EQ(error_of(c, {"--count", "0x10"}), "--count must be an integer in [1, 100], got '0x10'");
    EXPECT_EQ(error_of(c, {"--share", "nan"}), "--share must be a number in [0, 1], got 'nan'");
}

TEST(Command, NumbersAreReadAsTheValueChecked) {
    cli::Command c("normgen test", "");
    std::optional<double> fraction;
    c.add(share, fraction);
    c.parse({"--share", "5e-1"});
    EXPECT_EQ(fraction, 0.5);
}

TEST(Command, AModelsFieldErrorIsToldAsTheOptionDeclaredToFillTheField) {
    cli::Command c("normgen test", "");
    tb::DeviceOptions o;
    cli::add_device_options(c, o);
    c.parse({"--ff-set", "floating"});
    try {
        c.telling([&] { return tb::device_config(o); });
        FAIL() << "floating is no --ff-set";
    } catch (const FieldError&) {
        FAIL() << "a FieldError left the command untold";
    } catch (const InputError& e) {
        const std::string text = e.what();
        EXPECT_EQ(text.rfind("--ff-set must be", 0), 0u) << text;  // the field flip_flop_set
        EXPECT_EQ(text.find("flip_flop_set"), std::string::npos) << text;
    }
}

TEST(Command, AFieldNoOptionOfTheCommandFillsStaysAsTheModelNamesIt) {
    cli::Command c("normgen test", "");
    std::optional<long long> value;
    c.add(count, value);
    const FieldError error({"counter_width", "count"}, "counter_width and count disagree");
    EXPECT_EQ(c.told(error), "counter_width and --count disagree");
}

TEST(Command, HelpEndsTheCommandWithExitCodeZeroBeforeTheBodyRuns) {
    cli::Command c("normgen test", "a test command");
    std::optional<long long> value;
    c.add(count, value);
    bool ran = false;
    testing::internal::CaptureStdout();
    const int code = c.run({"--help"}, [&] {
        ran = true;
        return 1;
    });
    const std::string help = testing::internal::GetCapturedStdout();
    EXPECT_EQ(code, 0);
    EXPECT_FALSE(ran);
    EXPECT_NE(help.find("--count K"), std::string::npos) << help;
    EXPECT_NE(help.find("things counted, 1..100 (default 10)"), std::string::npos) << help;
}

}  // namespace
