// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The tables generated from the headers (api_generated.inc, included by module.cpp only) as the
// binding files see them: per function its overloads and docstring, per struct its field texts.
#ifndef RESECTION_PYTHON_API_HPP
#define RESECTION_PYTHON_API_HPP

#include <string>
#include <vector>

#include "call.hpp"

namespace resection_py {

struct ApiFunction
{
    const char* name;
    const char* doc;
    std::vector<ApiVariant> variants;
};
struct ApiField
{
    const char* name;
    const char* doc;
};
struct ApiStruct
{
    const char* name;
    const char* doc;
    std::vector<ApiField> fields;
};
struct ApiEnumValue
{
    const char* enumName;
    const char* name;
    int value;
};

//! The struct `name` of the headers (std::logic_error when the table has none).
const ApiStruct& apiStruct(const std::string& name);

//! The docstring of field `field` of `s` (std::logic_error when the header has no such field).
const char* fieldDoc(const ApiStruct& s, const char* field);

}  // namespace resection_py

#endif
