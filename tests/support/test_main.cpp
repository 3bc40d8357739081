// SPDX-License-Identifier: MIT
// Test entry point. Our own main() keeps SystemC's from winning the link (its main would call
// sc_main and run no test). Each test builds its own virtual platform in a fresh kernel.
#include <cstdlib>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 1);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
