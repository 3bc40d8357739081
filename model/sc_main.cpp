// SPDX-License-Identifier: MIT
// libsystemc.so defines main(), which calls sc_main. Programs that use the model have their own
// main() (an object file wins over the shared library's), so this is never reached.
#include <cstdio>

extern "C" int sc_main(int, char**)
{
    std::fprintf(stderr, "revolver: sc_main is not an entry point of this program\n");
    return 1;
}
