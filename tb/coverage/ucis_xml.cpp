#include "coverage/ucis_xml.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>

namespace normgen::coverage {

namespace {
std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string now_iso() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    return buf;
}

const char* kind_name(BinKind k) {
    switch (k) {
        case BinKind::ignore: return "ignore";
        case BinKind::illegal: return "illegal";
        default: return "bins";
    }
}

void options(std::ostream& o, const char* indent, int at_least, const char* extra) {
    o << indent << "<options weight=\"1\" goal=\"100\" at_least=\"" << at_least << '"' << extra << "/>\n";
}

void write_group(std::ostream& o, const Covergroup& g) {
    const std::string name = escaped(g.name());
    o << "    <covergroupCoverage>\n      <cgInstance name=\"" << name << "\" key=\"0\">\n";
    options(o, "        ", 1, " per_instance=\"false\" merge_instances=\"true\"");
    o << "        <cgId cgName=\"" << name << "\" moduleName=\"" << name << "\">\n"
      << "          <cginstSourceId file=\"1\" line=\"1\" inlineCount=\"1\"/>\n"
      << "          <cgSourceId file=\"1\" line=\"1\" inlineCount=\"1\"/>\n        </cgId>\n";
    for (const Coverpoint& cp : g.coverpoints()) {
        o << "        <coverpoint name=\"" << escaped(cp.name()) << "\" key=\"0\">\n";
        options(o, "          ", cp.at_least(), " auto_bin_max=\"64\" detect_overlap=\"false\"");
        for (const Bin& b : cp.bins())
            o << "          <coverpointBin name=\"" << escaped(b.name) << "\" type=\"" << kind_name(b.kind)
              << "\" key=\"0\">\n            <range from=\"-1\" to=\"-1\">\n              <contents coverageCount=\""
              << b.count << "\"/>\n            </range>\n          </coverpointBin>\n";
        o << "        </coverpoint>\n";
    }
    for (const Cross& c : g.crosses()) {
        o << "        <cross name=\"" << escaped(c.name) << "\" key=\"0\">\n";
        options(o, "          ", c.at_least, "");
        for (std::size_t cp : c.coverpoints)
            o << "          <crossExpr>" << escaped(g.coverpoints()[cp].name()) << "</crossExpr>\n";
        for (const auto& [bin, count] : c.bins)
            o << "          <crossBin name=\"" << escaped(bin) << "\" key=\"0\" type=\"default\">\n"
              << "            <index>-1</index>\n            <contents coverageCount=\"" << count
              << "\"/>\n          </crossBin>\n";
        o << "        </cross>\n";
    }
    o << "      </cgInstance>\n    </covergroupCoverage>\n";
}
}  // namespace

void write_ucis(const Model& model, std::ostream& o, const std::string& test_name) {
    const std::string date = now_iso();
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<UCIS xmlns:ucis=\"http://www.w3.org/2001/XMLSchema-instance\" writtenBy=\"normgen\" writtenTime=\"" << date
      << "\" ucisVersion=\"1.0\">\n"
      << "  <sourceFiles fileName=\"__null__file__\" id=\"1\"/>\n"
      << "  <historyNodes historyNodeId=\"0\" logicalName=\"" << escaped(test_name) << "\" kind=\"1\" testStatus=\""
      << (model.passed ? "true" : "false") << "\" cmd=\"" << escaped(test_name) << "\" date=\"" << date
      << "\" toolCategory=\"UCIS:simulator\" ucisVersion=\"1.0\" vendorId=\"normgen\" vendorTool=\"normgen\""
         " vendorToolVersion=\"1\"/>\n"
      << "  <instanceCoverages name=\"normgen_tb\" key=\"0\" instanceId=\"0\" moduleName=\"normgen_tb\">\n"
      << "    <id file=\"1\" line=\"1\" inlineCount=\"1\"/>\n";
    for (const Covergroup* g : model.all()) write_group(o, *g);
    o << "  </instanceCoverages>\n</UCIS>\n";
}

bool write_ucis_file(const Model& model, const std::string& path, const std::string& test_name) {
    const std::string partial = path + ".partial";
    {
        std::ofstream out(partial);
        if (!out) return false;
        write_ucis(model, out, test_name);
        out.close();
        if (!out) return false;
    }
    if (std::rename(partial.c_str(), path.c_str()) == 0) return true;
    std::remove(partial.c_str());
    return false;
}

}  // namespace normgen::coverage
