// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Reading the golden JSON files of test/data with cv::FileStorage.
#ifndef RESECTION_TEST_JSON_DATA_HPP
#define RESECTION_TEST_JSON_DATA_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace resection_test {

inline std::string dataPath(const std::string& name)
{
    return std::string(RESECTION_TEST_DATA_DIR) + "/" + name;
}

//! A JSON array of numbers.
inline std::vector<double> readNumbers(const cv::FileNode& node)
{
    std::vector<double> out;
    for (const cv::FileNode& item : node)
        out.push_back(static_cast<double>(item));
    return out;
}

//! A JSON array of arrays of numbers.
inline std::vector<std::vector<double>> readRows(const cv::FileNode& node)
{
    std::vector<std::vector<double>> out;
    for (const cv::FileNode& row : node)
        out.push_back(readNumbers(row));
    return out;
}

inline std::vector<cv::Point3d> readPoints3(const cv::FileNode& node)
{
    std::vector<cv::Point3d> out;
    for (const std::vector<double>& r : readRows(node))
        out.emplace_back(r.at(0), r.at(1), r.at(2));
    return out;
}

inline std::vector<cv::Point2d> readPoints2(const cv::FileNode& node)
{
    std::vector<cv::Point2d> out;
    for (const std::vector<double>& r : readRows(node))
        out.emplace_back(r.at(0), r.at(1));
    return out;
}

}  // namespace resection_test

#endif
