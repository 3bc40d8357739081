// SPDX-License-Identifier: MIT
// What the libFuzzer harnesses share (docs/reliability.md): the readers take paths, so each input
// is written to a file in the process's own scratch folder (on tmpfs where there is one), beside
// a detached data file that headers may name, and every input is read through the same code a
// user's file takes. Nothing here is the product's code.
#ifndef RV_TESTS_FUZZ_SUPPORT_H
#define RV_TESTS_FUZZ_SUPPORT_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace rv::fuzz {

// The process's scratch folder, made once and removed at exit.
inline const std::string& scratch()
{
    static const std::string dir = [] {
        std::string base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        if (const char* t = std::getenv("RV_FUZZ_SCRATCH")) base = t;
        std::string pattern = base + "/rv-fuzz-XXXXXX";
        if (mkdtemp(pattern.data()) == nullptr) {
            std::perror("fuzz: mkdtemp");
            std::abort();
        }
        const std::string made = pattern;
        static const std::string for_exit = made;
        std::atexit([] {
            const std::string cmd = "rm -rf '" + for_exit + "'";
            if (std::system(cmd.c_str()) != 0)
                std::fprintf(stderr, "fuzz: cannot remove scratch\n");
        });
        return made;
    }();
    return dir;
}

// Writes bytes to scratch()/name (replacing it) and returns its path.
inline std::string write_file(const std::string& name, const uint8_t* data, size_t size)
{
    const std::string path = scratch() + "/" + name;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr || (size > 0 && std::fwrite(data, 1, size, f) != size) ||
        std::fclose(f) != 0) {
        std::perror(("fuzz: write " + path).c_str());
        std::abort();
    }
    return path;
}

} // namespace rv::fuzz

#endif
