#include <normgen/explore/form_registry.hpp>

#include <normgen/explore/deering_form.hpp>
#include <normgen/explore/feedback_form.hpp>
#include <normgen/ref/input_error.hpp>
#include <normgen/explore/linear_renorm_form.hpp>
#include <normgen/explore/list_parse.hpp>
#include <normgen/explore/lookahead_form.hpp>
#include <normgen/explore/lyon_form.hpp>
#include <normgen/explore/patent_form.hpp>
#include <normgen/explore/reinsch_form.hpp>
#include <normgen/explore/reinsch_scaled_form.hpp>
#include <normgen/explore/restart_form.hpp>
#include <normgen/explore/slerp_form.hpp>

namespace normgen::explore {

namespace {
// Bad input in the list of forms names the field `forms` (the command line tells it as its option).
FieldError forms_error(const std::string& message) { return FieldError({"forms"}, "forms" + message); }

template <typename F>
std::unique_ptr<Form> plain(long long) {
    return std::make_unique<F>();
}

std::unique_ptr<Form> deering(long long size) {
    if (size & (size - 1))
        throw forms_error(": the deering table size must be a power of two, got " + std::to_string(size));
    return std::make_unique<DeeringForm>(static_cast<int>(size));
}

// `name` or `name:example` of each form (listed forms only, if asked), joined by `separator`.
std::string names(const char* separator, bool listed_only, bool examples) {
    std::string text;
    for (const FormEntry& e : form_table()) {
        if (listed_only && !e.listed) continue;
        if (!text.empty()) text += separator;
        text += e.name;
        if (e.parameter) text += std::string(":") + (examples ? e.example : e.parameter);
    }
    return text;
}

long long parameter(const std::string& spec, const std::string& form, const std::string& what, long long min,
                    long long max) {
    if (spec.size() <= form.size() + 1)
        throw forms_error(": " + form + " needs " + what + ", e.g. " + form + ":" +
                          std::to_string(min < 16 ? 16 : min));
    std::vector<long long> value;
    try {
        value = parse_int_list(spec.substr(form.size() + 1), "forms " + form + ":" + what, min, max);
    } catch (const InputError& e) {
        throw FieldError({"forms"}, e.what());  // "forms restart:period K must list ...": its first word the field
    }
    if (value.size() != 1) throw forms_error(": " + form + " takes one " + what + ", got '" + spec + "'");
    return value.front();
}
}  // namespace

const std::vector<FormEntry>& form_table() {
    static const std::vector<FormEntry> table = {
        {"patent", nullptr, nullptr, 0, 0, nullptr, true, plain<PatentForm>},
        {"feedback", nullptr, nullptr, 0, 0, nullptr, true, plain<FeedbackForm>},
        {"reinsch", nullptr, nullptr, 0, 0, nullptr, true, plain<ReinschForm>},
        {"reinsch-scaled", "G", "guard bits G", 0, max_reinsch_guard_bits, "12", true,
         [](long long g) -> std::unique_ptr<Form> { return std::make_unique<ReinschScaledForm>(static_cast<int>(g)); }},
        {"restart", "K", "period K", min_restart_period, max_restart_period, "16", true,
         [](long long k) -> std::unique_ptr<Form> { return std::make_unique<RestartForm>(k); }},
        {"lookahead", "K", "look-ahead K", 1, max_lookahead, "2", false,
         [](long long k) -> std::unique_ptr<Form> { return std::make_unique<LookaheadForm>(static_cast<int>(k)); }},
        {"lyon", nullptr, nullptr, 0, 0, nullptr, true, plain<LyonForm>},
        {"deering", "T", "table size T", 2, DeeringForm::max_table_size, "256", true, deering},
        {"linear-renorm", nullptr, nullptr, 0, 0, nullptr, true, plain<LinearRenormForm>},
        {"slerp", nullptr, nullptr, 0, 0, nullptr, true, plain<SlerpForm>},
    };
    return table;
}

const std::string form_names_help = names(", ", false, false);
const std::string listed_forms_help = names(", ", true, false);
const std::string default_widths_forms = names(",", true, true);
const std::string default_sweep_forms = form_table().front().name;

std::unique_ptr<Form> make_form(const std::string& spec) {
    for (const FormEntry& e : form_table()) {
        const std::string name = e.name;
        if (!e.parameter) {
            if (spec == name) return e.make(0);
        } else if (spec.rfind(name, 0) == 0 && (spec.size() == name.size() || spec[name.size()] == ':')) {
            return e.make(parameter(spec, name, e.what, e.min, e.max));
        }
    }
    throw forms_error(": unknown form '" + spec + "' (one of " + form_names_help + ")");
}

std::unique_ptr<Form> make_form(const std::string& spec, const std::string& option) {
    try {
        return make_form(spec);
    } catch (const InputError& e) {
        std::string message = e.what();
        const std::string field = "forms";
        if (message.rfind(field, 0) == 0) message.erase(0, field.size());
        throw InputError(option + message);
    }
}

std::vector<std::unique_ptr<Form>> parse_forms(const std::string& list) {
    std::vector<std::string> specs;
    try {
        specs = split_list(list, "forms");
    } catch (const InputError& e) {
        throw FieldError({"forms"}, e.what());
    }
    std::vector<std::unique_ptr<Form>> forms;
    forms.reserve(specs.size());
    for (const std::string& spec : specs) forms.push_back(make_form(spec));
    return forms;
}

}  // namespace normgen::explore
