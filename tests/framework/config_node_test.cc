#include "framework/config_node.h"
#include <gtest/gtest.h>
TEST(ConfigNode, Placeholder) { EXPECT_TRUE(true); }
