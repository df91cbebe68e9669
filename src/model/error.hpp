// Errors the core raises; capi/ turns them into statuses and messages.
#pragma once

#include <stdexcept>
#include <string>

namespace kj {

enum class ErrorCode : int {
    InvalidArgument = 1,
    OutOfRange,  // unknown body or joint index
    NotFound,    // unknown name
    DuplicateName,
    InvalidState,    // the call does not apply to this mechanism or joint
    NumericFailure,  // the linear algebra backend failed
};

class Error : public std::runtime_error {
public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const { return code_; }

private:
    ErrorCode code_;
};

}  // namespace kj
