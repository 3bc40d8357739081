// SPDX-License-Identifier: MIT
// Test entry point. Our own main() keeps SystemC's from winning the link (its main would call
// sc_main and run no test). Each test builds its own virtual platform in a fresh kernel.
#include <cstdlib>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    setenv("SC_COPYRIGHT_MESSAGE", "DISABLE", 1);
    // Every platform a test builds (and every revolver it runs) checks the TLM-2.0 base
    // protocol in each binding, unless the caller says REVOLVER_PROTOCOL_CHECK=0.
    setenv("REVOLVER_PROTOCOL_CHECK", "1", 0);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
