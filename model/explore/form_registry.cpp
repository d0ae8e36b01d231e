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

const char* const form_names_help =
    "patent, feedback, reinsch, reinsch-scaled:G, restart:K, lookahead:K, lyon, deering:T, linear-renorm, slerp";

namespace {
long long parameter(const std::string& spec, const std::string& form, const std::string& what, long long min,
                    long long max) {
    const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (spec.size() <= form.size() + 1)
        throw InputError("--forms: " + form + " needs " + what + ", e.g. " + form + ":" + std::to_string(min < 16 ? 16 : min));
    const std::vector<long long> value = parse_int_list(spec.substr(form.size() + 1), "--forms " + form + ":" + what, min, max);
    if (value.size() != 1) throw InputError("--forms: " + form + " takes one " + what + ", got '" + spec + "'");
    return value.front();
}
}  // namespace

std::unique_ptr<Form> make_form(const std::string& spec) {
    if (spec == "patent") return std::make_unique<PatentForm>();
    if (spec == "reinsch") return std::make_unique<ReinschForm>();
    if (spec == "feedback") return std::make_unique<FeedbackForm>();
    if (spec.rfind("reinsch-scaled", 0) == 0 && (spec.size() == 14 || spec[14] == ':'))
        return std::make_unique<ReinschScaledForm>(
            static_cast<int>(parameter(spec, "reinsch-scaled", "guard bits G", 0, max_reinsch_guard_bits)));
    if (spec == "lyon") return std::make_unique<LyonForm>();
    if (spec == "linear-renorm") return std::make_unique<LinearRenormForm>();
    if (spec == "slerp") return std::make_unique<SlerpForm>();
    if (spec.rfind("restart", 0) == 0 && (spec.size() == 7 || spec[7] == ':'))
        return std::make_unique<RestartForm>(parameter(spec, "restart", "period K", min_restart_period, max_restart_period));
    if (spec.rfind("lookahead", 0) == 0 && (spec.size() == 9 || spec[9] == ':'))
        return std::make_unique<LookaheadForm>(static_cast<int>(parameter(spec, "lookahead", "look-ahead K", 1, max_lookahead)));
    if (spec.rfind("deering", 0) == 0 && (spec.size() == 7 || spec[7] == ':')) {
        const long long size = parameter(spec, "deering", "table size T", 2, DeeringForm::max_table_size);
        if (size & (size - 1)) throw InputError("--forms: the deering table size must be a power of two, got " + std::to_string(size));
        return std::make_unique<DeeringForm>(static_cast<int>(size));
    }
    throw InputError("--forms: unknown form '" + spec + "' (one of " + form_names_help + ")");
}

std::unique_ptr<Form> make_form(const std::string& spec, const std::string& option) {
    try {
        return make_form(spec);
    } catch (const InputError& e) {
        std::string message = e.what();
        const std::string list_option = "--forms";
        if (message.rfind(list_option, 0) == 0) message.erase(0, list_option.size());
        throw InputError(option + message);
    }
}

std::vector<std::unique_ptr<Form>> parse_forms(const std::string& list) {
    std::vector<std::unique_ptr<Form>> forms;
    for (const std::string& spec : split_list(list, "--forms")) forms.push_back(make_form(spec));
    return forms;
}

}  // namespace normgen::explore
