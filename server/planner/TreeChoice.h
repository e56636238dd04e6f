#pragma once

#include "planner/TreeNode.h"

#include <cstdint>
#include <vector>

namespace feint::planner {

/// What the commit analysis found: the root child to commit and, when it analysed the tree,
/// every node's values by node index (Figure 6.6's value; dodging, the best leaf below by
/// health, then that leaf's path minimum avoid rate). Returned by value: nothing of it lives
/// on in the tree between calls.
struct TreeChoice {
    NodeIndex child = kNoNode;  ///< kNoNode when the root has no child
    std::vector<float> value;   ///< Figure 6.6 per node
    std::vector<float> health;  ///< the best leaf health below (dodging)
    std::vector<float> avoid;   ///< that leaf's path minimum avoid rate
    std::int64_t analysed = 0;  ///< nodes the analysis visited
};

}  // namespace feint::planner
