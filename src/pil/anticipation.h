// Module 2 of section 3.2: action anticipation for a state whose association is unknown.
#pragma once

#include <vector>

#include "pil/association_table.h"

namespace pil {

// The score q_a of every action for state s (equation 7): the largest of P(a | r_i)
// (equation 5) over the three attributes g, a, h of s and of P(a | r_i, r_j) (equation 6)
// over the three pairs, each counted over all rows of T that match. An attribute set with
// no matching observations gives the uniform 1/|A|, as the paper says.
std::vector<double> anticipate(const AssociationTable& table, const State& s);

// P(a | attributes) for one attribute set: use_g, use_a, use_h say which attributes of s
// must match (the building block of equations 5 and 6; exposed for tests).
std::vector<double> conditional(const AssociationTable& table, const State& s, bool use_g,
                                bool use_a, bool use_h);

}  // namespace pil
