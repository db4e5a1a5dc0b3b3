// An answer other than 200 from the API: the HTTP status and a one-line
// message, sent as {"error": message}.
#pragma once

#include <stdexcept>
#include <string>

namespace satinflow::server {

class ApiError : public std::runtime_error {
public:
    ApiError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
    int status() const { return status_; }

private:
    int status_;
};

// The usual reason phrase's meaning for our statuses, as a message for
// answers that carry none of their own (e.g. 404 "no such path").
std::string default_message(int status);

}  // namespace satinflow::server
