// SPDX-License-Identifier: BSD-3-Clause
// placeholder replaced below
#include <gtest/gtest.h>
TEST(ShadingMath, Placeholder) { EXPECT_TRUE(true); }
