// The table of forms: each form made from its own name, the lists and defaults read from it, and
// the configurations of a form over the axes it uses.
#include <gtest/gtest.h>

#include <normgen/explore/form_registry.hpp>
#include <normgen/explore/sweep_grid.hpp>
#include <normgen/ref/input_error.hpp>

using namespace normgen;
using namespace normgen::explore;

TEST(FormRegistry, EveryFormIsMadeFromItsOwnName) {
    for (const FormEntry& e : form_table()) {
        const std::string spec = e.parameter ? std::string(e.name) + ":" + e.example : std::string(e.name);
        EXPECT_EQ(make_form(spec)->name(), spec);
        if (e.parameter) {
            EXPECT_THROW(make_form(std::string(e.name) + ":" + std::to_string(e.max + 1)), InputError) << e.name;
            EXPECT_THROW(make_form(e.name), InputError) << e.name;
        }
    }
}

TEST(FormRegistry, TheListsAndDefaultsAreTheTablesForms) {
    std::size_t listed = 0;
    for (const FormEntry& e : form_table()) {
        listed += e.listed;
        EXPECT_NE(form_names_help.find(std::string(e.name) + (e.parameter ? std::string(":") + e.parameter : "")),
                  std::string::npos)
            << e.name;
    }
    EXPECT_EQ(
        form_names_help,
        "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lookahead:K, lyon, deering:T, linear-renorm, slerp");
    EXPECT_EQ(listed_forms_help,
              "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lyon, deering:T, linear-renorm, slerp");
    EXPECT_EQ(default_widths_forms,
              "patent,feedback,reinsch,reinsch-scaled:12,restart:16,lyon,deering:256,linear-renorm,slerp");
    EXPECT_EQ(parse_forms(default_widths_forms).size(), listed);
    EXPECT_EQ(default_sweep_forms, "patent");
}

TEST(FormConfigurations, UnusedAxesHoldOnePlaceholderInCsvOrder) {
    const ConfigAxes axes{{8, 9}, {10, 11}, {ref::Rounding::truncate, ref::Rounding::nearest}, {0, 1}};
    const auto patent = form_configurations(*make_form("patent"), axes);
    ASSERT_EQ(patent.size(), 16u);
    EXPECT_EQ(patent[0].width, 8);
    EXPECT_EQ(patent[0].cos_width, 10);
    EXPECT_EQ(patent[0].rounding, ref::Rounding::truncate);
    EXPECT_EQ(patent[0].carry_in, 0);
    EXPECT_EQ(patent[1].carry_in, 1);
    EXPECT_EQ(patent[2].rounding, ref::Rounding::nearest);
    EXPECT_EQ(patent[4].cos_width, 11);
    EXPECT_EQ(patent[8].width, 9);
    const auto slerp = form_configurations(*make_form("slerp"), axes);
    ASSERT_EQ(slerp.size(), 2u);
    for (const ref::ArithConfig& a : slerp) {
        EXPECT_EQ(a.cos_width, 16);
        EXPECT_EQ(a.rounding, ref::Rounding::nearest);
        EXPECT_EQ(a.carry_in, 1);
    }
    EXPECT_EQ(slerp[1].width, 9);
    const ConfigAxes too_narrow{{5}, {10}, {ref::Rounding::nearest}, {1}};
    EXPECT_THROW(form_configurations(*make_form("patent"), too_narrow), InputError);
}
