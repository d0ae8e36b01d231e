#include "error_line.hpp"

#include <cctype>
#include <map>

namespace normgen::cli {

std::string option_of(const std::string& field) {
    static const std::map<std::string, std::string> renamed = {{"flip_flop_set", "--ff-set"}, {"ff41_data", "--ff41-d"}};
    if (const auto it = renamed.find(field); it != renamed.end()) return it->second;
    std::string option = "--" + field;
    for (char& c : option)
        if (c == '_') c = '-';
    return option;
}

std::string option_message(const InputError& error) {
    std::string text = error.what();
    const auto* fields = dynamic_cast<const FieldError*>(&error);
    if (!fields) return text;
    const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
    for (const std::string& field : fields->fields()) {
        const std::string option = option_of(field);
        for (std::size_t at = text.find(field); at != std::string::npos; at = text.find(field, at)) {
            const bool whole = (at == 0 || !word(text[at - 1])) && (at + field.size() == text.size() || !word(text[at + field.size()]));
            if (!whole) {
                at += field.size();
                continue;
            }
            text.replace(at, field.size(), option);  // the first only: a value quoted later stays as given
            break;
        }
    }
    return text;
}

}  // namespace normgen::cli
