#pragma once
// Bad user input (an option, a vector, a width): the CLI prints the message and exits 2.
#include <stdexcept>
#include <string>
#include <vector>

namespace normgen {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Bad input in named fields of a model structure, the message naming them as the structure
// does ("width must be in [6, 48], got 5"); a front end renames them (tb/app: to its options).
class FieldError : public InputError {
public:
    FieldError(std::vector<std::string> fields, const std::string& message)
        : InputError(message), fields_(std::move(fields)) {}
    const std::vector<std::string>& fields() const { return fields_; }

private:
    std::vector<std::string> fields_;
};

}  // namespace normgen
