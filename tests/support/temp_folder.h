// SPDX-License-Identifier: MIT
// A fixture with a temporary folder of its own per test (removed afterwards), and a helper that
// writes a file there: for the tests of file formats and scenes.
#ifndef RV_TESTS_SUPPORT_TEMP_FOLDER_H
#define RV_TESTS_SUPPORT_TEMP_FOLDER_H

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace rv::test {

class temp_folder_test : public testing::Test {
protected:
    void SetUp() override
    {
        m_dir = std::filesystem::temp_directory_path() /
                ("rv_test_" + std::to_string(::getpid()) + "_" +
                 testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "_" +
                 testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    // Writes `bytes` to the file `name` in the folder; its path.
    std::string write(const std::string& name, const std::string& bytes) const
    {
        const std::string p = (m_dir / name).string();
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }

    std::filesystem::path m_dir;
};

} // namespace rv::test

#endif
