// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The scratch directory, names, damaged files and file checks of the file generators.
#include "fuzz_files.hpp"

#include "fuzz_block.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace rfuzz {

namespace fs = std::filesystem;

namespace {

std::string* g_scratch = nullptr;

void removeScratch()
{
    std::error_code ec;
    if (g_scratch)
        fs::remove_all(*g_scratch, ec);
}

void writeText(const std::string& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

//! [begin, end) of the k-th (mod count) number token of the text; false when there is none.
bool numberToken(const std::string& s, unsigned k, size_t& begin, size_t& end)
{
    std::vector<std::pair<size_t, size_t>> tokens;
    for (size_t i = 0; i < s.size();)
    {
        const bool start = (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-') &&
                           (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1])));
        if (!start)
        {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                                s[j] == '-' || s[j] == '+'))
            ++j;
        tokens.emplace_back(i, j);
        i = j;
    }
    if (tokens.empty())
        return false;
    begin = tokens[k % tokens.size()].first, end = tokens[k % tokens.size()].second;
    return true;
}

}  // namespace

const std::string& scratchDir()
{
    if (!g_scratch)
    {
        const char* tmp = std::getenv("TMPDIR");
        std::string tmpl = std::string(tmp && *tmp ? tmp : "/tmp") + "/resection_fuzz_XXXXXX";
        std::vector<char> buf(tmpl.begin(), tmpl.end());
        buf.push_back('\0');
        if (!mkdtemp(buf.data()))
            throw std::runtime_error("fuzz: cannot create a scratch directory under " + tmpl);
        g_scratch = new std::string(buf.data());
        std::atexit(removeScratch);
    }
    return *g_scratch;
}

std::string pickFileName(Tape& t, Call& c, bool& plain)
{
    static const char* const names[10] = {"block.yml",
                                          "block.json",
                                          "block.yaml",
                                          "block.xml",
                                          "block.json.gz",
                                          "",
                                          "missing/dir/block.yml",
                                          ".",
                                          "long",
                                          "a \"quoted\" name.yml"};
    const int k = t.choose(10, 5);
    plain = k < 5;
    std::string name = names[k];
    if (k == 8)
        name = std::string(300, 'x') + ".yml";
    c.note(std::string("file '") + (k == 8 ? "x{300}.yml" : names[k]) + "'");
    if (k >= 5 && k <= 8)
        c.bad(BAD_NAME, "a file that cannot be written");
    if (k == 3)  // cv::FileStorage would write XML, which the readers do not read back
        c.bad(BAD_NAME, ".xml is not supported");
    if (k == 5)
        return "";
    return k == 7 ? scratchDir() : scratchDir() + "/" + name;
}

std::string pickDirectory(Tape& t, Call& c, bool& plain)
{
    static const char* const names[5] = {"model", "existing", "nested/missing/model", "", "file"};
    const int k = t.choose(5, 3);
    plain = k < 3;
    c.note(std::string("directory '") + names[k] + "'");
    std::error_code ec;
    const std::string path = scratchDir() + "/" + names[k];
    if (k >= 3)
        c.bad(BAD_NAME, "not a directory");
    if (k == 3)
        return "";
    fs::remove_all(path, ec);
    if (k == 1)
        fs::create_directories(path, ec);
    if (k == 4)
        writeText(path, "not a directory\n");
    return path;
}

std::vector<cv::String> pickImageNames(Tape& t, Call& c, int n, bool noneAllowed, bool countMatters)
{
    std::vector<cv::String> names;
    for (int i = 0; i < n; ++i)
        names.push_back("IMG_" + std::to_string(1000 + i) + ".JPG");
    const int k = t.choose(10, noneAllowed ? 2 : 1);
    static const char* const what[10] = {"",      "none",  "n-1",    "n+1",        "empty",
                                         "twice", "space", "quotes", "colon-hash", "utf-8"};
    if (k > 0)
        c.note(std::string("imageNames:") + what[k]);
    const size_t last = names.empty() ? 0 : names.size() - 1;
    switch (k)
    {
    case 1: names.clear(); break;
    case 2:
        if (!names.empty())
            names.pop_back();
        if (countMatters && !names.empty())  // n - 1 = 0 names is none: "image_<i>" (the headers)
            c.bad(BAD_MISMATCH, "imageNames n-1");
        break;
    case 3:
        names.push_back("extra.JPG");
        if (countMatters)
            c.bad(BAD_MISMATCH, "imageNames n+1");
        break;
    case 4:
        if (n > 0)
            names[last] = "", c.bad(BAD_NAME, "an empty image name");
        break;
    case 5:
        if (n > 1)
            names[last] = names[0], c.bad(BAD_NAME, "an image name twice");
        break;
    case 6:
        if (n > 0)
            names[last] = "my photo " + names[last];
        break;
    case 7:
        if (n > 0)
            names[last] = "\"q'" + names[last] + "\"";
        break;
    case 8:
        if (n > 0)
            names[last] = "- a: #b" + names[last];
        break;
    default:
        if (n > 0)
            names[last] =
                "Ma\xc3\x9f"
                "e_\xe6\x97\xa5.jpg";
        break;
    }
    return names;
}

bool damageFile(Tape& t, Call& c, const std::string& path)
{
    const int k = t.choose(12, 1);
    if (k == 0)
        return false;
    std::string s = readText(path);
    const unsigned at = t.u32();
    static const char* const tokens[10] = {".nan",     ".inf",       "1e999",   "-1",
                                           "0.5",      "2147483648", "\"abc\"", "[ 1, 2 ]",
                                           "{ a: 1 }", "-.inf"};
    const int which = t.pick(10);
    static const char* const what[12] = {"",           "truncated", "byte",        "line deleted",
                                         "line twice", "number",    "number",      "number",
                                         "empty",      "junk",      "a directory", "number"};
    c.note(std::string("file damaged: ") + what[k]);
    size_t b = 0, e = 0;
    switch (k)
    {
    case 1: s.resize(s.empty() ? 0 : at % s.size()); break;
    case 2:
        if (!s.empty())
            s[at % s.size()] = static_cast<char>(t.u8());
        break;
    case 3:
    case 4: {
        const size_t newline = s.empty() ? std::string::npos : s.rfind('\n', at % s.size());
        b = newline == std::string::npos ? 0 : newline + 1;
        e = s.find('\n', b);
        e = e == std::string::npos ? s.size() : e + 1;
        const std::string line = s.substr(b, e - b);
        s.erase(b, e - b);
        if (k == 4)
            s.insert(b, line + line);
        break;
    }
    case 8: s.clear(); break;
    case 9: {
        Rng rng(at);
        s.assign(64 + at % 512, '\0');
        for (char& ch : s)
            ch = static_cast<char>(rng.next());
        break;
    }
    case 10: {
        std::error_code ec;
        fs::remove_all(path, ec);
        fs::create_directories(path, ec);
        return true;
    }
    default:
        if (numberToken(s, at, b, e))
        {
            c.note(std::string("number '") + s.substr(b, e - b) + "' -> " + tokens[which]);
            s.replace(b, e - b, tokens[which]);
        }
        break;
    }
    writeText(path, s);
    return true;
}

ReaderFile prepareReaderFile(Tape& t, Call& c, const Call& writer, const char* stem,
                             const std::function<void(const std::string&)>& write)
{
    ReaderFile f;
    f.path = scratchDir() + "/" + stem + (t.pick(2) ? ".json" : ".yml");
    c.note(writer.description() + " | " + f.path.substr(f.path.rfind('/') + 1));
    std::error_code ec;
    fs::remove_all(f.path, ec);
    try
    {
        write(f.path);
        f.written = true;
    }
    catch (const cv::Exception&)
    {
        c.note("not written");
    }
    f.damaged = damageFile(t, c, f.path);
    return f;
}

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void checkTextFinite(Call& c, const std::string& what, const std::string& text)
{
    std::string lower(text.size(), ' ');
    std::transform(text.begin(), text.end(), lower.begin(),
                   [](char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const char* token : {"nan", "inf"})
        for (size_t i = lower.find(token); i != std::string::npos; i = lower.find(token, i + 1))
        {
            const bool before = i == 0 || !std::isalnum(static_cast<unsigned char>(lower[i - 1]));
            const size_t j = i + 3;
            const bool after = j >= lower.size() ||
                               !std::isalnum(static_cast<unsigned char>(lower[j])) ||
                               lower.compare(i, 8, "infinity") == 0;
            if (before && after)
            {
                const std::string line = text.substr(text.rfind('\n', i) + 1, 60);
                c.finite(what + " at '" + line.substr(0, line.find('\n')) + "'",
                         std::numeric_limits<double>::quiet_NaN());
                return;
            }
        }
}

double pickInlierThreshold(Tape& t, Call& c)
{
    static const double thresholds[6] = {0,    2, -1, 0.5, std::numeric_limits<double>::quiet_NaN(),
                                         1e300};
    const double threshold = thresholds[t.choose(6, 4)];
    c.note("inlierThreshold " + num(threshold));
    if (std::isnan(threshold))  // a distance, not a coordinate: 1e300 is no rule's
        c.bad(BAD_NONFINITE, "inlierThreshold NaN");
    return threshold;
}

void markStorableNames(Call& c, const std::vector<cv::String>& names)
{
    for (const cv::String& n : names)
        if (!n.empty() && (n.front() == '"' || n.front() == '\'') && n.back() == n.front())
            return c.bad(BAD_NAME, "an image name enclosed in matching quotes");
}

void markColmapInputs(Call& c, const PhotoScene& s, const std::vector<cv::String>& names)
{
    markValues(c, "observations", s.rows);
    for (size_t i = 0; i < names.size() && i < s.oriented.size(); ++i)
        if (s.oriented[i] && names[i].find(' ') != std::string::npos)
            c.bad(BAD_NAME, "the name of an oriented photograph has white space");
}

void checkColmapFiles(Call& c, const std::string& dir)
{
    for (const char* name : {"cameras.txt", "images.txt", "points3D.txt"})
    {
        const std::string text = readText(dir + "/" + name);
        c.contract(!text.empty(), std::string(name) + " missing or empty after a normal return");
        checkTextFinite(c, name, text);
    }
}

namespace {

//! The ids argument: CV_32S Nx1 (most), CV_64F Nx1, CV_32S 1xN; hostile: 0.5 added, Nx2, none.
void idsArgument(Tape& t, Call& c, PhotoScene& s)
{
    const int n = static_cast<int>(s.ids.size()), k = t.choose(6, 3);
    static const char* const what[6] = {"32S Nx1", "64F Nx1", "32S 1xN", "0.5", "Nx2", "none"};
    c.note(std::string("pointIds{") + what[k] + "}");
    cv::Mat m(n, 1, CV_64F);
    for (int i = 0; i < n; ++i)
        m.at<double>(i) = s.ids[i];
    InputArg& a = s.idsArg;
    a.holder = InputArg::H_MAT;
    switch (k)
    {
    case 1: a.mat = m; break;
    case 2:
        m.convertTo(a.mat, CV_32S);
        a.mat = n > 0 ? cv::Mat(a.mat.t()) : a.mat;
        break;
    case 3:
        a.mat = m.clone();
        if (n > 0)
            a.mat.at<double>(n - 1) += 0.5, c.bad(BAD_PARAM, "pointIds 0.5");
        break;
    case 4:
        cv::hconcat(m, m, a.mat);
        if (n > 0)
            c.bad(BAD_LAYOUT, "pointIds Nx2");
        break;
    case 5:
        a.holder = InputArg::H_NONE;  // a mismatch unless the points are none too (pickPhotoScene)
        break;
    default: m.convertTo(a.mat, CV_32S); break;
    }
}

//! Up to one hostile value: NaN, Inf or 1e300 in a point or in an observation.
void editScene(Tape& t, Call& c, PhotoScene& s)
{
    const int k = t.choose(8, 5);
    if (k < 5)
        return;
    static const double values[3] = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(), 1e300};
    const double v = values[k - 5];
    const unsigned at = t.u16();
    std::vector<double>& target = (t.pick(2) == 0 || s.rows.empty()) ? s.xyz : s.rows;
    if (target.empty())
        return;
    target[at % target.size()] = v;
    c.note("value " + num(v) + (&target == &s.xyz ? " in points" : " in observations"));
}

}  // namespace

PhotoScene pickPhotoScene(Tape& t, Call& c)
{
    PhotoScene s;
    Rng rng(t.u32());
    s.images = 1 + t.pick(8);
    s.points = t.choose(8, 7) == 7 ? 0 : t.between(1, 40);
    const bool sparseIds = t.pick(2) == 1;
    for (int i = 0; i < s.points; ++i)
    {
        s.X.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        s.ids.push_back(sparseIds ? 1000 + 7 * i : 1 + i);
        s.xyz.insert(s.xyz.end(), s.X.back().val, s.X.back().val + 3);
    }
    s.rays.assign(s.points, 0);
    for (int j = 0; j < s.images; ++j)
    {
        const double a = 6.283185307179586 * j / s.images;
        s.C.emplace_back(5 * std::cos(a), 5 * std::sin(a), rng.uniform(0.5, 1.5));
        s.R.push_back(lookAtOrigin(s.C.back(), rng.uniform(-0.3, 0.3)));
        s.oriented.push_back(j == 0 || rng.unit() < 0.85);
        for (int i = 0; i < s.points; ++i)
        {
            const cv::Vec3d x = s.R[j] * (s.X[i] - s.C[j]);
            if (!(x[2] > 0))
                continue;
            s.rows.insert(s.rows.end(), {double(j), s.ids[i], 1000 * x[0] / x[2] + 500,
                                         1000 * x[1] / x[2] + 400});
            s.rays[i] += 1;
        }
    }
    c.note("photos{" + std::to_string(s.images) + " photos, " + std::to_string(s.points) +
           " points, " + std::to_string(s.rows.size() / 4) + " observations}");
    editScene(t, c, s);
    s.obs.holder = InputArg::H_MAT;
    s.obs.mat = cv::Mat(static_cast<int>(s.rows.size() / 4), 4, CV_64F, s.rows.data()).clone();
    idsArgument(t, c, s);
    s.pointsArg = pointsArg(t, c, "points", s.xyz, 3);
    if (s.pointsArg.count >= 0 && s.pointsArg.count != s.points &&
        s.idsArg.holder != InputArg::H_NONE)
        c.bad(BAD_MISMATCH, "points and pointIds differ in count");
    // No pointIds and no points (an empty Mat) are 0 placed points, what orientBlock returns when
    // it places none: valid. No pointIds for given points are a mismatch.
    if (s.idsArg.holder == InputArg::H_NONE && s.pointsArg.count != 0)
        c.bad(BAD_MISMATCH, "no pointIds for the points");
    return s;
}

void pickRays(Tape& t, Call& c, PhotoScene& s)
{
    const int k = t.choose(3, 2);
    InputArg& a = s.raysArg;
    if (k == 1)
        return c.note("rays{none}");
    std::vector<double> r = s.rays;
    if (k == 2)
        r.push_back(2), c.bad(BAD_MISMATCH, "one ray count too many"), c.note("rays{n+1}");
    a.holder = InputArg::H_MAT;
    cv::Mat(r, true).convertTo(a.mat, CV_32S);
}

}  // namespace rfuzz
