// The covergroup mechanics (coverage/covergroup.hpp) and the UCIS XML they are written as.
#include <gtest/gtest.h>

#include <sstream>

#include "coverage/covergroup.hpp"
#include "coverage/ucis_xml.hpp"

using namespace normgen::coverage;

namespace {
long long count_of(const Coverpoint& cp, const std::string& bin) {
    for (const Bin& b : cp.bins())
        if (b.name == bin) return b.count;
    ADD_FAILURE() << "no bin " << bin;
    return -1;
}
}  // namespace

TEST(Covergroup, CountsEachSampleInEveryBinHoldingItAndIgnoredValuesInTheIgnoreBinOnly) {
    Covergroup g("g");
    g.coverpoint("n")
        .value("3", 3)
        .range("3_to_8", 3, 8)
        .above("above_8", 8)
        .value("5", 5, BinKind::ignore)
        .value("0", 0, BinKind::illegal);
    for (double v : {3.0, 5.0, 7.0, 9.0, 100.0}) g.sample({{"n", v}});
    const Coverpoint& n = g.coverpoints()[0];
    EXPECT_EQ(count_of(n, "3"), 1);
    EXPECT_EQ(count_of(n, "3_to_8"), 2);  // 3 and 7; 5 is ignored
    EXPECT_EQ(count_of(n, "above_8"), 2);
    EXPECT_EQ(count_of(n, "5"), 1);
    EXPECT_TRUE(g.illegal_hits().empty());
    g.sample({{"n", 0.0}});
    ASSERT_EQ(g.illegal_hits().size(), 1u);
    EXPECT_EQ(g.illegal_hits()[0], "g.n.0");
}

TEST(Covergroup, CrossCountsTheCombinationsSampledTogetherLessItsIgnoredOnes) {
    Covergroup g("g");
    g.coverpoint("a").enumerated({"a0", "a1"});
    g.coverpoint("b").enumerated({"b0", "b1", "b2"});
    g.cross("a_x_b", {"a", "b"}, 1, [](const std::vector<std::string>& c) { return c[0] == "a0" && c[1] == "b2"; });
    const Cross& c = g.crosses()[0];
    ASSERT_EQ(c.bins.size(), 5u);
    g.sample({{"a", 1}, {"b", 2}});
    g.sample({{"a", 1}, {"b", 2}});
    g.sample({{"a", 0}, {"b", 2}});  // ignored combination
    g.sample({{"a", 0}});            // b not sampled: no cross sample
    for (const auto& [name, count] : c.bins) EXPECT_EQ(count, name == "<a1,b2>" ? 2 : 0) << name;
    EXPECT_EQ(count_of(g.coverpoints()[0], "a0"), 2);
    EXPECT_THROW(g.sample({{"nope", 1}}), std::logic_error);
}

TEST(UcisXml, WritesEveryCovergroupWithItsBinKindsAtLeastAndEscapedCrossNames) {
    Model m;
    m.handshake.sample({{"transition_34_35", 1}});
    std::ostringstream out;
    write_ucis(m, out, "a \"test\" & more");
    const std::string xml = out.str();
    for (const char* group : {"line", "configuration", "handshake", "misuse", "tlm", "timing"})
        EXPECT_NE(xml.find(std::string("<cgId cgName=\"") + group + "\""), std::string::npos) << group;
    EXPECT_NE(xml.find("type=\"illegal\""), std::string::npos);
    EXPECT_NE(xml.find("type=\"ignore\""), std::string::npos);
    EXPECT_NE(xml.find("name=\"&lt;zero,3&gt;\""), std::string::npos);  // the psi x span cross
    EXPECT_NE(xml.find("logicalName=\"a &quot;test&quot; &amp; more\""), std::string::npos);
    EXPECT_NE(xml.find("<coverpointBin name=\"idle_to_busy\" type=\"bins\" key=\"0\">\n            <range from=\"-1\" "
                       "to=\"-1\">\n              <contents coverageCount=\"1\"/>"),
              std::string::npos);
}
