// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Files of the tests: a fresh temporary directory per test, reading and writing a whole file, and
// running the program resection_block (RESECTION_BLOCK_APP, when it is built).
#ifndef RESECTION_TEST_TEST_FILES_HPP
#define RESECTION_TEST_TEST_FILES_HPP

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace resection_test {

//! A fresh directory per test (named after the test and the process), removed afterwards.
class TempDir
{
public:
    TempDir()
    {
        const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("resection_test_" + std::to_string(::getpid()) + "_" + t->test_suite_name() + "_" +
                 t->name());
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

//! The whole file as a string ("" when it cannot be read).
inline std::string slurp(const std::string& path)
{
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

inline void spit(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

#ifdef RESECTION_BLOCK_APP
//! Runs resection_block with `args` (stderr to `log`, stdout to `log`.out); its exit code.
inline int runBlockApp(const std::string& args, const std::string& log)
{
    const std::string command = std::string("'") + RESECTION_BLOCK_APP + "' " + args + " 2> '" +
                                log + "' > '" + log + ".out'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
#endif

}  // namespace resection_test

#endif
