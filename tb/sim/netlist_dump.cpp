#include "sim/netlist_dump.hpp"

namespace normgen::tb {

namespace {
bool is_leaf_module(const sc_core::sc_object& object) {
    for (const sc_core::sc_object* child : object.get_child_objects())
        if (dynamic_cast<const sc_core::sc_module*>(child)) return false;
    return true;
}

void collect(const sc_core::sc_object& object, std::vector<std::pair<std::string, std::string>>& out) {
    const bool leaf = is_leaf_module(object);
    for (sc_core::sc_object* child : object.get_child_objects()) {
        if (auto* module = dynamic_cast<sc_core::sc_module*>(child)) {
            collect(*module, out);
        } else if (auto* port = dynamic_cast<sc_core::sc_port_base*>(child); port && leaf) {
            const auto* bound = dynamic_cast<const sc_core::sc_object*>(port->get_interface());
            out.emplace_back(port->name(), bound ? bound->name() : "(unbound)");
        }
    }
}
}  // namespace

std::vector<std::pair<std::string, std::string>> netlist_of(const sc_core::sc_object& root) {
    std::vector<std::pair<std::string, std::string>> netlist;
    collect(root, netlist);
    return netlist;
}

}  // namespace normgen::tb
