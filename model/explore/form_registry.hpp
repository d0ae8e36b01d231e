#pragma once
// `--forms` names to Form objects: patent, reinsch, restart:K, lookahead:K, lyon, deering:T, linear-renorm, slerp.
#include <memory>
#include <string>
#include <vector>

#include <normgen/explore/form.hpp>

namespace normgen::explore {

extern const char* const form_names_help;  // one line listing the accepted names

std::unique_ptr<Form> make_form(const std::string& spec);  // throws InputError naming --forms
// One form given by an option of its own (render's --form): its errors name that option.
std::unique_ptr<Form> make_form(const std::string& spec, const std::string& option);
std::vector<std::unique_ptr<Form>> parse_forms(const std::string& list);

// Bounds of the form parameters.
constexpr long long min_restart_period = 3;  // a segment must contain a recurrence step
constexpr long long max_restart_period = 1LL << 20;

}  // namespace normgen::explore
