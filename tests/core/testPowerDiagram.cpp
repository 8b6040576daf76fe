#include <froth/BallGeometry.h>
#include <gtest/gtest.h>
TEST(BallGeometry, placeholder) { EXPECT_NEAR(froth::capVolume(1.0, 0.0), 2.0 / 3.0 * froth::pi, 1e-15); }
