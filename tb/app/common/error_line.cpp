#include "app/common/error_line.hpp"

#include <map>
#include <regex>

namespace normgen::cli {

std::string option_of(const std::string& field) {
    static const std::map<std::string, std::string> renamed = {{"flip_flop_set", "--ff-set"},
                                                               {"ff41_data", "--ff41-d"}};
    if (const auto it = renamed.find(field); it != renamed.end()) return it->second;
    std::string option = "--" + field;
    for (char& c : option)
        if (c == '_') c = '-';
    return option;
}

std::string option_message(const InputError& error) {
    std::string text = error.what();
    if (const auto* fields = dynamic_cast<const FieldError*>(&error))
        for (const std::string& field : fields->fields()) {
            // Its first appearance as a whole word only: a value quoted later stays as given.
            const std::regex whole("(^|[^A-Za-z0-9_-])" + field + "(?![A-Za-z0-9_-])");
            text = std::regex_replace(text, whole, "$1" + option_of(field), std::regex_constants::format_first_only);
        }
    return text;
}

}  // namespace normgen::cli
