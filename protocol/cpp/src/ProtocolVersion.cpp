#include "protocol/ProtocolVersion.h"

#include <algorithm>

namespace feint::protocol {

std::vector<int> supportedVersions() {
    return {kProtocolVersion, 6, 5, 4, 3, 2, 1};
}

std::optional<int> negotiateVersion(const std::vector<int>& offered,
                                    const std::vector<int>& supported) {
    std::optional<int> best;
    for (const int version : offered) {
        if (std::find(supported.begin(), supported.end(), version) != supported.end()) {
            if (!best || version > *best)
                best = version;
        }
    }
    return best;
}

}  // namespace feint::protocol
