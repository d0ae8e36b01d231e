// The table of forms: each form made from its own name, the lists and defaults read from it.
#include <gtest/gtest.h>

#include <normgen/explore/form_registry.hpp>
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
                  std::string::npos) << e.name;
    }
    EXPECT_EQ(form_names_help, "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lookahead:K, lyon, deering:T, linear-renorm, slerp");
    EXPECT_EQ(listed_forms_help, "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lyon, deering:T, linear-renorm, slerp");
    EXPECT_EQ(default_widths_forms, "patent,feedback,reinsch,reinsch-scaled:12,restart:16,lyon,deering:256,linear-renorm,slerp");
    EXPECT_EQ(parse_forms(default_widths_forms).size(), listed);
    EXPECT_EQ(default_sweep_forms, "patent");
}
