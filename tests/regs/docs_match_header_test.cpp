// SPDX-License-Identifier: MIT
// docs/register-map.md is what regmap_doc prints; docs/driver-api.md names every function and
// status of revolver.h. Either drifting from the header fails here.
#include <array>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace {

std::string read_file(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string run(const std::string& command)
{
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    if (p == nullptr) return out;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    pclose(p);
    return out;
}

const std::string k_src = RV_SOURCE_DIR;

TEST(Docs, RegisterMapIsGeneratedFromTheHeader)
{
    const std::string generated = run(RV_REGMAP_DOC_EXE);
    ASSERT_FALSE(generated.empty());
    EXPECT_EQ(read_file(k_src + "/docs/register-map.md"), generated)
        << "run `cmake --build build -t update-docs`";
}

TEST(Docs, DriverApiNamesEveryFunctionAndStatus)
{
    const std::string header = read_file(k_src + "/driver/include/revolver/revolver.h");
    const std::string doc = read_file(k_src + "/docs/driver-api.md");
    ASSERT_FALSE(header.empty());
    ASSERT_FALSE(doc.empty());
    std::set<std::string> names;
    const std::regex function(R"(\b(rv_[a-z_]+)\s*\()");
    const std::regex status(R"(\b(RV_(OK|ERR_[A-Z_]+))\s*=)");
    for (auto it = std::sregex_iterator(header.begin(), header.end(), function);
         it != std::sregex_iterator(); ++it) {
        names.insert((*it)[1]);
    }
    for (auto it = std::sregex_iterator(header.begin(), header.end(), status);
         it != std::sregex_iterator(); ++it) {
        names.insert((*it)[1]);
    }
    EXPECT_GT(names.size(), 30u);
    for (const std::string& n : names) {
        EXPECT_NE(doc.find("`" + n), std::string::npos) << n << " is not in docs/driver-api.md";
    }
    // And the doc names nothing the headers lack (revolver_regs.h has the shared functions).
    const std::string regs = read_file(k_src + "/driver/include/revolver/revolver_regs.h");
    const std::string socket_hal =
        read_file(k_src + "/driver/include/revolver/revolver_socket_hal.h");
    ASSERT_FALSE(regs.empty());
    ASSERT_FALSE(socket_hal.empty());
    const std::regex doc_name(R"(`(rv_[a-z_]+|RV_(OK|ERR_[A-Z_]+))\b)");
    for (auto it = std::sregex_iterator(doc.begin(), doc.end(), doc_name);
         it != std::sregex_iterator(); ++it) {
        const std::string n = (*it)[1];
        if (n.rfind("rv_vp", 0) == 0 || n.rfind("rv_hal", 0) == 0) continue; // other headers
        EXPECT_TRUE(names.count(n) || header.find(n) != std::string::npos ||
                    socket_hal.find(n + "(") != std::string::npos ||
                    regs.find("static inline uint32_t " + n + "(") != std::string::npos ||
                    regs.find("static inline uint64_t " + n + "(") != std::string::npos)
            << n
            << " is in the doc but not in revolver.h, revolver_socket_hal.h or revolver_regs.h";
    }
}

// docs/vp-protocol.md's tables say what revolver_vp_protocol.h defines: every operation's number
// and name, every refusal's status, and the socket HAL's functions.
TEST(Docs, VpProtocolMatchesItsHeader)
{
    const std::string header = read_file(k_src + "/driver/include/revolver/revolver_vp_protocol.h");
    const std::string socket_hal =
        read_file(k_src + "/driver/include/revolver/revolver_socket_hal.h");
    const std::string doc = read_file(k_src + "/docs/vp-protocol.md");
    ASSERT_FALSE(header.empty());
    ASSERT_FALSE(doc.empty());
    const std::regex op(R"(#define RV_VP_OP_([A-Z0-9_]+) +([0-9]+)u)");
    const std::regex refusal(R"(#define RV_VP_REFUSED_[A-Z_]+ \((-[0-9]+)\))");
    const std::regex function(R"(\b(rv_socket_hal_[a-z_]+)\()");
    int ops = 0, refusals = 0;
    for (auto it = std::sregex_iterator(header.begin(), header.end(), op);
         it != std::sregex_iterator(); ++it, ++ops) {
        const std::string row = "| " + (*it)[2].str() + " | " + (*it)[1].str() + " |";
        EXPECT_NE(doc.find(row), std::string::npos) << row << " is not in docs/vp-protocol.md";
    }
    for (auto it = std::sregex_iterator(header.begin(), header.end(), refusal);
         it != std::sregex_iterator(); ++it, ++refusals) {
        const std::string row = "| " + (*it)[1].str() + " |";
        EXPECT_NE(doc.find(row), std::string::npos) << row << " is not in docs/vp-protocol.md";
    }
    EXPECT_EQ(ops, 6);
    EXPECT_EQ(refusals, 5);
    for (auto it = std::sregex_iterator(socket_hal.begin(), socket_hal.end(), function);
         it != std::sregex_iterator(); ++it) {
        EXPECT_NE(doc.find("`" + (*it)[1].str()), std::string::npos) << (*it)[1].str();
    }
}

} // namespace
