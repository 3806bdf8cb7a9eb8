// Shared test main. Tests that need randomness seed their own generator locally, so no
// result depends on test order.
#include <gtest/gtest.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
