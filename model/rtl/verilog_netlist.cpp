#include <normgen/rtl/verilog_netlist.hpp>

#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <normgen/rtl/leaf_block.hpp>
#include <normgen/rtl/verilog_blocks.hpp>

namespace normgen::rtl {

namespace {
using sc_core::sc_interface;
using sc_core::sc_module;
using sc_core::sc_object;
using sc_core::sc_port_base;

const sc_interface* channel_of(const sc_port_base& port) { return port.get_interface(); }
bool is_input(const sc_port_base& port) { return std::string(port.kind()) == "sc_in"; }

bool is_wire(const sc_interface* channel) { return dynamic_cast<const sc_core::sc_signal_in_if<bool>*>(channel); }

std::vector<const sc_port_base*> ports_of(const sc_module& m) {
    std::vector<const sc_port_base*> ports;
    for (const sc_object* child : m.get_child_objects())
        if (auto* p = dynamic_cast<const sc_port_base*>(child)) ports.push_back(p);
    return ports;
}

std::vector<const sc_module*> modules_of(const sc_module& m) {
    std::vector<const sc_module*> modules;
    for (const sc_object* child : m.get_child_objects())
        if (auto* c = dynamic_cast<const sc_module*>(child)) modules.push_back(c);
    return modules;
}

std::string range(int width) { return width == 1 ? "" : "[" + std::to_string(width - 1) + ":0] "; }

std::string hierarchical_name(const sc_module& m) {
    if (dynamic_cast<const pin::NormalsDevice*>(&m)) return top_module;
    if (auto* s = dynamic_cast<const pin::Slice*>(&m)) return std::string("slice_") + s->numbers.axis;
    if (auto* r = dynamic_cast<const pin::TwoInputRegister*>(&m))
        return r->storage().output() == pin::RegisterOutput::inverted ? "two_input_register_fig3"
                                                                      : "two_input_register_fig4";
    if (dynamic_cast<const pin::ControlUnit*>(&m)) return "control_unit";
    throw std::logic_error(std::string("no Verilog module for ") + m.name());
}

// What the whole elaborated device says about each net: its width, whether a block drives it
// and whether one reads it.
struct Nets {
    std::map<const sc_interface*, int> width;
    std::set<const sc_interface*> driven, read;

    void add_leaf_ports(const sc_module& m, const LeafBlock& leaf) {
        for (const sc_port_base* p : ports_of(m)) {
            const sc_interface* c = channel_of(*p);
            const auto bus = leaf.bus_widths.find(p->basename());
            const int w = bus == leaf.bus_widths.end() ? 1 : bus->second;
            if (is_wire(c) != (w == 1) || (width.count(c) && width[c] != w))
                throw std::logic_error(std::string("width of ") + p->name() + " disagrees with its net");
            width[c] = w;
            (is_input(*p) ? read : driven).insert(c);
        }
    }
    void collect(const sc_module& m) {
        if (auto leaf = describe_leaf(m)) return add_leaf_ports(m, *leaf);
        for (const sc_module* c : modules_of(m)) collect(*c);
    }
};

class Writer {
public:
    Writer(const pin::NormalsDevice& device, std::string header) : header_(std::move(header)) {
        nets_.collect(device);
        for (const sc_port_base* p : ports_of(device))
            (is_input(*p) ? nets_.driven : nets_.read).insert(channel_of(*p));
        emit(device);
    }

    std::vector<VerilogFile> files() const {
        std::vector<VerilogFile> files;
        files.reserve(leaf_order_.size() + hierarchical_.size() + 1);
        std::string list;
        for (const std::string& name : leaf_order_) files.push_back({name + ".v", header_ + leaf_module_source(name)});
        for (const auto& [name, text] : hierarchical_) files.push_back({name + ".v", header_ + text});
        for (const VerilogFile& f : files) list += f.name + "\n";
        files.push_back({"files.f", list});
        return files;
    }

private:
    std::string emit(const sc_module& m) {
        if (auto leaf = describe_leaf(m)) {
            if (!leaves_.count(leaf->module)) leaf_order_.push_back(leaf->module);
            leaves_.insert(leaf->module);
            return leaf->module;
        }
        std::map<const sc_module*, std::string> child_module;
        for (const sc_module* c : modules_of(m)) child_module[c] = emit(*c);

        const std::string name = hierarchical_name(m);
        std::ostringstream v;
        v << "// " << name << ": instances and nets as the pin model elaborates them.\nmodule " << name << " (\n";
        const auto ports = ports_of(m);
        for (std::size_t i = 0; i < ports.size(); ++i)
            v << "    " << (is_input(*ports[i]) ? "input  wire " : "output wire ")
              << range(nets_.width.at(channel_of(*ports[i]))) << ports[i]->basename()
              << (i + 1 < ports.size() ? ",\n" : "\n");
        v << ");\n";
        write_nets(m, v);
        for (const sc_module* c : modules_of(m)) write_instance(m, *c, child_module.at(c), v);
        v << "endmodule\n";

        for (const auto& [known, text] : hierarchical_)
            if (known == name && text != v.str())
                throw std::logic_error("two different bodies for Verilog module " + name);
        bool known = false;
        for (const auto& entry : hierarchical_) known = known || entry.first == name;
        if (!known) hierarchical_.emplace_back(name, v.str());
        return name;
    }

    // Every net of `m` some block port is bound to. A net no block drives is a constant (the
    // model's ground and logic_1); one no block reads is kept, as in the model and its VCD.
    void write_nets(const sc_module& m, std::ostream& v) const {
        for (const sc_object* child : m.get_child_objects()) {
            auto* c = dynamic_cast<const sc_interface*>(child);
            if (!c || dynamic_cast<const sc_port_base*>(child) || !nets_.width.count(c)) continue;
            const int w = nets_.width.at(c);
            if (!nets_.driven.count(c)) {
                if (w != 1) throw std::logic_error(std::string("no block drives bus ") + child->name());
                v << "    wire " << child->basename() << " = 1'b"
                  << dynamic_cast<const sc_core::sc_signal_in_if<bool>*>(c)->read() << ";\n";
            } else if (!nets_.read.count(c)) {
                v << "    /* verilator lint_off UNUSEDSIGNAL */  // read by no block\n"
                  << "    wire " << range(w) << child->basename() << ";\n"
                  << "    /* verilator lint_on UNUSEDSIGNAL */\n";
            } else {
                v << "    wire " << range(w) << child->basename() << ";\n";
            }
        }
    }

    // The name inside `m` of a net: its own net, or the one port of `m` bound to it.
    static std::string local_name(const sc_module& m, const sc_interface* channel) {
        if (auto* net = dynamic_cast<const sc_object*>(channel); net && net->get_parent_object() == &m)
            return net->basename();
        std::string found;
        for (const sc_port_base* p : ports_of(m)) {
            if (channel_of(*p) != channel) continue;
            if (!found.empty())
                throw std::logic_error(std::string("ports ") + found + " and " + p->basename() + " of " + m.name() +
                                       " share a net");
            found = p->basename();
        }
        if (found.empty()) throw std::logic_error(std::string("a net of ") + m.name() + " leaves it through no port");
        return found;
    }

    void write_instance(const sc_module& m, const sc_module& c, const std::string& module, std::ostream& v) const {
        v << "\n    " << module;
        if (auto leaf = describe_leaf(c); leaf && !leaf->parameters.empty()) {
            v << " #(";
            for (std::size_t i = 0; i < leaf->parameters.size(); ++i)
                v << (i ? ", ." : ".") << leaf->parameters[i].first << '(' << leaf->parameters[i].second << ')';
            v << ')';
        }
        v << ' ' << c.basename() << " (\n";
        const auto ports = ports_of(c);
        for (std::size_t i = 0; i < ports.size(); ++i)
            v << "        ." << ports[i]->basename() << '(' << local_name(m, channel_of(*ports[i])) << ')'
              << (i + 1 < ports.size() ? ",\n" : "\n");
        v << "    );\n";
    }

    std::string header_;
    Nets nets_;
    std::vector<std::string> leaf_order_;
    std::set<std::string> leaves_;
    std::vector<std::pair<std::string, std::string>> hierarchical_;  // post-order: the top last
};
}  // namespace

std::vector<VerilogFile> device_verilog(const pin::NormalsDevice& device, const std::string& header) {
    return Writer(device, header).files();
}

std::string verilog_header(const DeviceConfig& config) {
    std::string header = "// Generated by normgen verilog from the elaborated pin-level model; do not edit.\n//";
    for (const auto& [key, value] : config.describe()) header += " " + key + "=" + value;
    return header + "\n\n";
}

}  // namespace normgen::rtl
