#pragma once
// `--forms` names to Form objects, from one table of the forms: the lists of the help texts and
// the default forms of sweep and widths are read from it.
#include <memory>
#include <string>
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::explore {

// One form of the table: `name`, or `name:P` for a form with a parameter.
struct FormEntry {
    const char* name;
    const char* parameter = nullptr;  // its letter in the help (G, K, T); none: the form takes none
    const char* what = nullptr;       // the parameter in error texts ("period K")
    long long min = 0, max = 0;       // the parameter's range
    const char* example = nullptr;    // the documented example parameter (widths runs the listed forms with it)
    bool listed = true;               // in sweep's --forms help and widths' default forms
    std::unique_ptr<Form> (*make)(long long parameter);
};

// Every form, in the order the help lists them.
const std::vector<FormEntry>& form_table();

extern const std::string form_names_help;      // every form: "patent, feedback, ..., reinsch-scaled:G, ..."
extern const std::string listed_forms_help;    // the listed forms, so
extern const std::string default_widths_forms; // the listed forms with their example parameters, comma-separated
extern const std::string default_sweep_forms;  // the patent's own form, the table's first

std::unique_ptr<Form> make_form(const std::string& spec);  // throws FieldError (forms)
// One form given by an option of its own (render's --form): its errors name that option, given by
// the command layer, instead of the field `forms`.
std::unique_ptr<Form> make_form(const std::string& spec, const std::string& option);
std::vector<std::unique_ptr<Form>> parse_forms(const std::string& list);

// Bounds of the form parameters.
constexpr long long min_restart_period = 3;  // a segment must contain a recurrence step
constexpr long long max_restart_period = 1LL << 20;

}  // namespace normgen::explore
