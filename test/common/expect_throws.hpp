// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Shared test helper: a call that must throw a cv::Exception of a given code whose message
// contains a fragment (the argument and the offending value).
#ifndef RESECTION_TEST_EXPECT_THROWS_HPP
#define RESECTION_TEST_EXPECT_THROWS_HPP

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <string>

namespace resection_test {

template <typename F>
void expectThrows(F f, int code, const std::string& fragment, const char* what)
{
    try
    {
        f();
        ADD_FAILURE() << what << ": no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_EQ(e.code, code) << what << ": " << e.err;
        EXPECT_NE(e.err.find(fragment), std::string::npos) << what << ": " << e.err;
    }
}

}  // namespace resection_test

#endif  // RESECTION_TEST_EXPECT_THROWS_HPP
