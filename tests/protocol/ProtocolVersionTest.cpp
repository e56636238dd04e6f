#include "protocol/ProtocolVersion.h"

#include <catch2/catch.hpp>

using feint::protocol::negotiateVersion;

TEST_CASE("negotiateVersion picks the highest version both sides speak", "[protocol]") {
    CHECK(negotiateVersion({1}) == 1);
    CHECK(negotiateVersion({3, 1, 2}, {1, 2}) == 2);
    CHECK(negotiateVersion({1, 2}, {2, 1}) == 2);
    CHECK(negotiateVersion({1, 2}) == 2);  // this codec speaks 7, 6, 5, 4, 3, 2 and 1
    CHECK(negotiateVersion({1, 2, 3}) == 3);
    CHECK(negotiateVersion({1, 2, 3, 4}) == 4);
    CHECK(negotiateVersion({1, 2, 3, 4, 5}) == 5);
    CHECK(negotiateVersion({1, 2, 3, 4, 5, 6}) == 6);
    CHECK(negotiateVersion({1, 2, 3, 4, 5, 6, 7}) == 7);
    CHECK(negotiateVersion({3}) == 3);
}

TEST_CASE("negotiateVersion gives nothing without a common version", "[protocol]") {
    CHECK_FALSE(negotiateVersion({8, 9}).has_value());
    CHECK_FALSE(negotiateVersion({}).has_value());
}
