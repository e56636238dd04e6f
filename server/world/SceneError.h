#pragma once

#include <stdexcept>

namespace feint::world {

/// A scene file that cannot be used; the message names the file, the object and the field.
class SceneError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace feint::world
