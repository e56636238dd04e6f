#pragma once

#include "bot/ServerUrl.h"

#include <stdexcept>
#include <string>

namespace feint::bot {

/// An HTTP request that failed: the message names the URL and why.
class HttpError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Fetches `path` from the server with a blocking HTTP/1.1 GET (Connection: close) and returns
/// the body of a 200 answer; throws HttpError otherwise. Bodies above `max_bytes` are refused.
std::string httpGet(const ServerUrl& server, const std::string& path,
                    std::size_t max_bytes = 64u << 20);

}  // namespace feint::bot
