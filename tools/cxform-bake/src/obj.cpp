// cxform-bake — streaming OBJ reader: one pass, a fixed read buffer, memory proportional to the
// mesh (the lists, the deduplicated vertices and the index buffer; never the file's text).
// Distributed under the Boost Software License, Version 1.0.
#include "obj.hpp"

#include <cerrno>
#include <algorithm>
#include <array>
#include <cfloat>
#include <cstring>
#include <memory>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#endif

#include "evaluate.hpp"  // parse_number (before any cxform header: it sets CXFORM_ASSERT_HANDLER)
#include "expression.hpp"
#include "huge_pages.hpp"

namespace cxform_bake {

std::size_t memory_source::read(char* buf, std::size_t n) {
    const std::size_t k = n < s_.size() ? n : s_.size();
    std::memcpy(buf, s_.data(), k);
    s_.remove_prefix(k);
    return k;
}

std::size_t file_source::read(char* buf, std::size_t n) {
    const std::size_t k = std::fread(buf, 1, n, f_);
    if (k == 0 && std::ferror(f_)) {
        input_error e(std::string("cannot read: ") + std::strerror(errno));
        e.file = file_;
        throw e;
    }
    return k;
}

std::size_t file_source::size_hint() const {
#if defined(__unix__) || defined(__APPLE__)
    struct stat st {};
    if (fstat(fileno(f_), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
    const long at = std::ftell(f_);
    if (at < 0 || st.st_size < at) return 0;
    return static_cast<std::size_t>(st.st_size - at);
#else
    return 0;
#endif
}

namespace {

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& msg) {
    input_error e(msg);
    e.file = file;
    e.line = line == 0 ? 1 : line;
    throw e;
}

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

/// What each byte is to the line scan: part of a field, a separator, a refused control byte, or
/// the start of a comment.
enum : unsigned char { byte_text, byte_space, byte_control, byte_hash };
constexpr std::array<unsigned char, 256> byte_classes = [] {
    std::array<unsigned char, 256> t{};
    for (std::size_t i = 0; i < 256; ++i) {
        const char c = static_cast<char>(static_cast<unsigned char>(i));
        t[i] = is_space(c) ? byte_space : (i < 0x20 || i == 0x7f) ? byte_control : i == '#' ? byte_hash : byte_text;
    }
    return t;
}();

/// The common spelling of an OBJ number, [-]digits[.digits] with few digits, read exactly: the
/// digits as an integer and the power of ten are both exact in T, so one IEEE division gives the
/// correctly rounded value (Clinger's fast path), the same bits as from_chars. False for any other
/// text, which parse_number then reads (or rejects).
template <class T>
bool quick_number(std::string_view t, T& x) {
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0 && !defined(__FAST_MATH__)
    static constexpr bool is_float = sizeof(T) == sizeof(float);
    static constexpr std::uint64_t max_digits = is_float ? (1u << 24) : (1ull << 53);  // exact in T
    static constexpr T pow10[] = {T(1e0),  T(1e1),  T(1e2),  T(1e3),  T(1e4),  T(1e5),  T(1e6),  T(1e7),
                                  T(1e8),  T(1e9),  T(1e10), T(1e11), T(1e12), T(1e13), T(1e14), T(1e15),
                                  T(1e16), T(1e17), T(1e18), T(1e19), T(1e20), T(1e21), T(1e22)};
    static constexpr std::size_t max_scale = is_float ? 10 : 22;  // 10^k exact in T
    const char* p = t.data();
    const char* const e = p + t.size();
    const bool neg = p != e && *p == '-';
    if (neg) ++p;
    std::uint64_t m = 0;
    std::size_t n = 0, scale = 0;
    const char* const int_start = p;
    for (; p != e && static_cast<unsigned char>(*p - '0') < 10; ++p, ++n)
        m = m * 10 + static_cast<std::uint64_t>(*p - '0');
    if (p == int_start || n > 19) return false;
    if (p != e) {
        if (*p != '.') return false;
        const char* const frac_start = ++p;
        for (; p != e && static_cast<unsigned char>(*p - '0') < 10; ++p, ++n)
            m = m * 10 + static_cast<std::uint64_t>(*p - '0');
        scale = static_cast<std::size_t>(p - frac_start);
        if (scale == 0 || p != e || n > 19) return false;
    }
    if (m > max_digits || scale > max_scale) return false;
    const T v = static_cast<T>(m) / pow10[scale];
    x = neg ? -v : v;
    return true;
#else
    (void)t;
    (void)x;
    return false;
#endif
}

/// The fields of one statement, split in place (no allocation).
struct fields {
    static constexpr std::size_t max = 64;  // no statement we read has more fields
    std::string_view f[max];
    std::size_t n = 0;
    bool more = false;  // the line had more than `max` fields
};

bool looks_numeric(std::string_view t) {
    // Decimal numbers only: digits, sign, point, exponent. Rejects nan/inf spellings and hex with
    // a message that says so (parse_number says "malformed" for the rest).
    bool digit = false;
    for (char c : t) {
        if (c >= '0' && c <= '9') {
            digit = true;
        } else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') {
            return false;
        }
    }
    return digit;
}

/// Open-addressing map from a (v, vt, vn) triple to its vertex number.
template <class Corner>
class corner_map {
public:
    /// Positions 0 .. nv - 1 may be looked up.
    void positions(std::size_t nv) {
        if (by_v_.size() < nv) {
            reserve_huge(by_v_, nv);
            by_v_.resize(nv, npos);
        }
    }
    std::uint32_t find_or_add(const Corner& c, std::vector<Corner>& corners) {
        // Most meshes pair each position with one (uv, normal): the vertex first made of a
        // position is looked up directly, and only the others go through the hash table.
        std::uint32_t& first = by_v_[c.v];
        if (first == npos) {
            first = static_cast<std::uint32_t>(corners.size());
            corners.push_back(c);
            return first;
        }
        const Corner& o = corners[first];
        if (o.vt == c.vt && o.vn == c.vn) return first;
        return find_or_add_hashed(c, corners);
    }

private:
    static constexpr std::uint32_t npos = 0xffffffffu;
    // The table holds the vertices that are not the first of their position (those are in by_v_).
    std::uint32_t find_or_add_hashed(const Corner& c, std::vector<Corner>& corners) {
        if ((count_ + 1) * 2 > slots_.size()) grow(corners);
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = hash(c) & mask;; i = (i + 1) & mask) {
            const std::uint32_t s = slots_[i];
            if (s == 0) {
                corners.push_back(c);
                slots_[i] = static_cast<std::uint32_t>(corners.size());
                ++count_;
                return static_cast<std::uint32_t>(corners.size()) - 1;
            }
            const Corner& o = corners[s - 1];
            if (o.v == c.v && o.vt == c.vt && o.vn == c.vn) return s - 1;
        }
    }

    static std::size_t hash(const Corner& c) {
        std::uint64_t h = c.v * 0x9e3779b97f4a7c15ull;
        h ^= (c.vt + 0x632be59bd9b4e019ull) * 0xc2b2ae3d27d4eb4full;
        h ^= (c.vn + 0x165667b19e3779f9ull) * 0x27d4eb2f165667c5ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
    void grow(const std::vector<Corner>& corners) {
        std::vector<std::uint32_t> s(slots_.empty() ? 1024 : slots_.size() * 2, 0);
        const std::size_t mask = s.size() - 1;
        for (const std::uint32_t id : slots_) {
            if (id == 0) continue;
            std::size_t i = hash(corners[id - 1]) & mask;
            while (s[i] != 0) i = (i + 1) & mask;
            s[i] = id;
        }
        slots_.swap(s);
    }
    std::vector<std::uint32_t> slots_;  // vertex number + 1, 0 = empty
    std::size_t count_ = 0;             // used slots
    std::vector<std::uint32_t> by_v_;
};

template <class T>
class reader {
public:
    /// `total`: the size of the input if known (0 if not), to size the lists ahead.
    reader(const std::string& file, std::size_t total) : file_(file), total_(total) {}

    /// `offset`: where the line starts in the input.
    void line(std::string_view s, std::size_t no, std::size_t offset) {
        line_ = no;
        offset_ = offset;
        // One pass: control bytes are refused, a '#' ends the statement, the rest is split into
        // fields in place.
        f_.n = 0;
        f_.more = false;
        const char* const b = s.data();
        const char* e = b + s.size();
        const char* field = nullptr;  // the start of the current field
        for (const char* q = b; q != e; ++q) {
            const unsigned char k = byte_classes[static_cast<unsigned char>(*q)];
            if (k == byte_text) {
                if (!field) field = q;
                continue;
            }
            if (field) {
                add_field(field, q);
                field = nullptr;
            }
            if (k == byte_space) continue;
            if (k == byte_control) control_byte(*q);
            for (const char* r = q + 1; r != e; ++r)
                if (byte_classes[static_cast<unsigned char>(*r)] == byte_control) control_byte(*r);
            e = q;  // '#': the rest is a comment
            break;
        }
        if (field) add_field(field, e);
        s = std::string_view(b, static_cast<std::size_t>(e - b));
        if (f_.n == 0) return;
        const std::string_view k = f_.f[0];
        if (k == "v") return position();
        if (k == "vn") return normal();
        if (k == "vt") return uv();
        if (k == "f") return face();
        if (k == "g" || k == "o") return group(s);
        // s, usemtl, mtllib, l, p, ...: not geometry that is baked
    }

    obj_mesh<T> finish() {
        close_group();
        if (!named_groups_) m_.groups.clear();
        return std::move(m_);
    }

private:
    void add_field(const char* b, const char* e) {
        if (f_.n == fields::max) {
            f_.more = true;  // the fields after the first 64 are not kept
            return;
        }
        f_.f[f_.n++] = std::string_view(b, static_cast<std::size_t>(e - b));
    }
    [[noreturn]] void control_byte(char c) const {
        fail(file_, line_, "control byte " + std::to_string(static_cast<unsigned char>(c)) + " (not a text OBJ file?)");
    }

    // Makes room for `add` more elements of a list whose lines started at input offset `since`:
    // doubling, or, once a megabyte of such lines has been read from an input of known size, the
    // size the rest of the input would give at the rate seen so far (address space only: the
    // pages never written are never touched), so a big mesh grows each list about once.
    template <class V>
    void room(V& v, std::size_t add, std::size_t& since) {
        if (v.capacity() - v.size() >= add) return;
        if (since == npos_offset) since = offset_;
        const std::size_t n = v.size() + add;
        std::size_t cap = std::max(n, 2 * v.capacity());
        const std::size_t seen = offset_ - since;
        if (total_ > offset_ && seen >= (std::size_t(1) << 20)) {
            const double est = static_cast<double>(n) * (static_cast<double>(total_ - since) / static_cast<double>(seen)) * 1.05;
            if (est > static_cast<double>(cap) && est < static_cast<double>(v.max_size()))
                cap = static_cast<std::size_t>(est);
        }
        v.reserve(cap);
        prefer_huge_pages(v.data(), v.capacity() * sizeof(*v.data()));
    }

    T number(std::string_view t) {
        T x;
        if (quick_number(t, x)) return x;
        try {
            return parse_number<T>(t, 0);
        } catch (const input_error& e) {
            // Only on the error path: say "not a number" for nan, inf, hex, words.
            if (!looks_numeric(t))
                fail(file_, line_, "'" + std::string(t.substr(0, 32)) + "' is not a finite decimal number");
            fail(file_, line_, e.what());
        }
    }

    void need(const char* what, std::size_t lo, std::size_t hi) {
        const std::size_t got = f_.n - 1;
        if (got < lo)
            fail(file_, line_, std::string("'") + what + "' needs " + std::to_string(lo) + " coordinate" +
                                   (lo == 1 ? "" : "s") + ", found " + std::to_string(got) + " (truncated file?)");
        if (got > hi || f_.more)
            fail(file_, line_, std::string("'") + what + "' has too many fields (" +
                                   (f_.more ? std::string("more than 64") : std::to_string(got)) + ")");
    }

    void position() {
        // v x y z [w] or, with vertex colours, v x y z r g b [w] (the colours are not baked).
        need("v", 3, 7);
        const std::size_t got = f_.n - 1;
        if (got == 3 || got == 4 || got == 6 || got == 7) {
            room(m_.v, 3, v_since_);
            for (std::size_t i = 0; i < 3; ++i) m_.v.push_back(number(f_.f[1 + i]));
            for (std::size_t i = 4; i <= got; ++i) (void)number(f_.f[i]);
            if (got == 4 || got == 7) {
                // A homogeneous position: only w = 1 is an ordinary point.
                const std::string_view w = got == 4 ? f_.f[4] : f_.f[7];
                double wv = 0;
                try {
                    wv = parse_number<double>(w, 0);  // the whole field: "1-5" is malformed, not 1
                } catch (const input_error& e) {
                    fail(file_, line_, e.what());
                }
                if (wv != 1.0)
                    fail(file_, line_, "homogeneous position with w = " + std::string(w.substr(0, 32)) +
                                           " (only w = 1 is supported)");
            }
            if (got >= 6) ++m_.ignored_colours;
        } else {
            fail(file_, line_, "'v' takes x y z [w] or x y z r g b, found " + std::to_string(got) + " values");
        }
        room(m_.v_line, 1, v_since_);
        m_.v_line.push_back(line32());
    }
    void normal() {
        need("vn", 3, 3);
        room(m_.vn, 3, vn_since_);
        room(m_.vn_line, 1, vn_since_);
        for (std::size_t i = 0; i < 3; ++i) m_.vn.push_back(number(f_.f[1 + i]));
        m_.vn_line.push_back(line32());
    }
    void uv() {
        need("vt", 1, 3);  // u [v [w]]: w (3D textures) is not baked
        room(m_.vt, 2, vt_since_);
        m_.vt.push_back(number(f_.f[1]));
        m_.vt.push_back(f_.n > 2 ? number(f_.f[2]) : T(0));
        if (f_.n > 3) (void)number(f_.f[3]);
    }
    std::uint32_t line32() const { return line_ > 0xffffffffu ? 0xffffffffu : static_cast<std::uint32_t>(line_); }

    // One index of a face corner: 1-based, or negative (relative to the end of the list so far).
    std::uint32_t index(std::string_view t, std::size_t count, const char* list) {
        bool neg = false;
        std::size_t i = 0;
        if (!t.empty() && (t[0] == '-' || t[0] == '+')) {
            neg = t[0] == '-';
            i = 1;
        }
        if (i == t.size()) fail(file_, line_, "face index '" + std::string(t.substr(0, 32)) + "' is not a number");
        std::uint64_t x = 0;
        for (; i < t.size(); ++i) {
            if (t[i] < '0' || t[i] > '9' || x > 0xffffffffull)
                fail(file_, line_, "face index '" + std::string(t.substr(0, 32)) + "' is not a valid index");
            x = x * 10 + static_cast<std::uint64_t>(t[i] - '0');
        }
        if (x == 0) fail(file_, line_, std::string("face index 0: OBJ indices start at 1 (or are negative)"));
        if (neg ? x > count : x > count)
            fail(file_, line_, std::string("face refers to ") + list + " " + (neg ? "-" : "") + std::to_string(x) +
                                   ", but " + std::to_string(count) + " " + (count == 1 ? "is" : "are") +
                                   " defined before this line");
        return static_cast<std::uint32_t>(neg ? count - x : x - 1);
    }

    // A plain positive index in 1 .. count: into x (0-based), p past it. False for anything else.
    static bool quick_index(const char*& p, const char* e, std::size_t count, std::uint32_t& x) {
        const char* const b = p;
        std::uint64_t v = 0;
        for (; p != e && static_cast<unsigned char>(*p - '0') < 10; ++p) {
            if (p - b == 10) return false;
            v = v * 10 + static_cast<std::uint64_t>(*p - '0');
        }
        if (p == b || v == 0 || v > count || v > 0xffffffffull) return false;
        x = static_cast<std::uint32_t>(v - 1);
        return true;
    }
    // The common corner: v, v/vt, v//vn or v/vt/vn with plain indices in range, in the form of the
    // first face. False (k unspecified) for anything else, which the general path reads or rejects.
    bool quick_corner(std::string_view t, std::size_t nv, std::size_t nt, std::size_t nn,
                      typename obj_mesh<T>::corner& k) const {
        const char* p = t.data();
        const char* const e = p + t.size();
        if (!quick_index(p, e, nv, k.v)) return false;
        bool has_t = false, has_n = false;
        k.vt = k.vn = obj_mesh<T>::npos;
        if (p != e) {
            if (*p++ != '/') return false;
            if (p != e && *p != '/') {
                if (!quick_index(p, e, nt, k.vt)) return false;
                has_t = true;
            }
            if (p != e) {
                if (*p++ != '/' || !quick_index(p, e, nn, k.vn)) return false;
                has_n = true;
            }
            if (!has_t && !has_n) return false;  // "v/": the general path
        }
        return p == e && has_t == m_.has_uvs && has_n == m_.has_normals;
    }

    void face() {
        const std::size_t n = f_.n - 1;
        if (n < 3)
            fail(file_, line_, "'f' needs at least 3 corners, found " + std::to_string(n) +
                                   (n == 0 ? " (truncated file?)" : ""));
        if (f_.more) fail(file_, line_, "'f' has more than 63 corners");
        const std::size_t nv = m_.v.size() / 3, nt = m_.vt.size() / 2, nn = m_.vn.size() / 3;
        room(m_.corners, n, f_since_);
        room(m_.indices, 3 * (n - 2), f_since_);
        map_.positions(nv);
        std::uint32_t ids[fields::max];
        for (std::size_t c = 0; c < n; ++c) {
            const std::string_view t = f_.f[1 + c];
            if (m_.faces != 0 || c != 0) {
                typename obj_mesh<T>::corner k;
                if (quick_corner(t, nv, nt, nn, k)) {
                    ids[c] = map_.find_or_add(k, m_.corners);
                    continue;
                }
            }
            // v, v/vt, v//vn or v/vt/vn
            const std::size_t s1 = t.find('/');
            const std::size_t s2 = s1 == std::string_view::npos ? s1 : t.find('/', s1 + 1);
            if (s2 != std::string_view::npos && t.find('/', s2 + 1) != std::string_view::npos)
                fail(file_, line_, "face corner '" + std::string(t.substr(0, 32)) + "' has more than v/vt/vn");
            typename obj_mesh<T>::corner k{};
            k.v = index(t.substr(0, s1), nv, "position");
            const std::string_view vt = s1 == std::string_view::npos ? std::string_view()
                                        : t.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
            const std::string_view vn = s2 == std::string_view::npos ? std::string_view() : t.substr(s2 + 1);
            if (s2 != std::string_view::npos && vn.empty())
                fail(file_, line_, "face corner '" + std::string(t.substr(0, 32)) + "' ends with '/'");
            k.vt = vt.empty() ? obj_mesh<T>::npos : index(vt, nt, "uv");
            k.vn = vn.empty() ? obj_mesh<T>::npos : index(vn, nn, "normal");
            const bool has_t = !vt.empty(), has_n = !vn.empty();
            if (m_.faces == 0 && c == 0) {
                m_.has_uvs = has_t;
                m_.has_normals = has_n;
                form_line_ = line_;
            } else if (has_t != m_.has_uvs || has_n != m_.has_normals) {
                fail(file_, line_, std::string("face corner '") + std::string(t.substr(0, 32)) + "' " +
                                       (has_t != m_.has_uvs ? (has_t ? "has a uv" : "has no uv")
                                                            : (has_n ? "has a normal" : "has no normal")) +
                                       ", unlike the first face (line " + std::to_string(form_line_) +
                                       "): every corner must carry the same attributes");
            }
            ids[c] = map_.find_or_add(k, m_.corners);
        }
        ++m_.faces;
        auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
            m_.indices.push_back(ids[a]);
            m_.indices.push_back(ids[b]);
            m_.indices.push_back(ids[c]);
        };
        if (n == 3) {
            tri(0, 1, 2);
        } else if (n == 4) {
            // Split along the shorter diagonal (as tinyobjloader does): better for non-planar quads.
            auto p = [&](std::size_t c, std::size_t i) { return m_.v[3 * m_.corners[ids[c]].v + i]; };
            T d02 = 0, d13 = 0;
            for (std::size_t i = 0; i < 3; ++i) {
                const T a = p(2, i) - p(0, i), b = p(3, i) - p(1, i);
                d02 += a * a;
                d13 += b * b;
            }
            if (d02 < d13) {
                tri(0, 1, 2);
                tri(0, 2, 3);
            } else {
                tri(0, 1, 3);
                tri(1, 2, 3);
            }
        } else {
            ++m_.polygons_over_4;
            for (std::size_t c = 1; c + 1 < n; ++c) tri(0, c, c + 1);  // a fan: convex polygons
        }
    }

    void close_group() {
        if (m_.groups.empty()) return;
        auto& g = m_.groups.back();
        g.index_count = m_.indices.size() - g.first_index;
        if (g.index_count == 0) m_.groups.pop_back();
    }
    void group(std::string_view s) {
        named_groups_ = true;
        // The name is the rest of the line (OBJ allows several group names: kept together).
        const std::size_t b = s.find_first_not_of(" \t", 1);
        std::string_view name = b == std::string_view::npos ? std::string_view() : s.substr(b);
        while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
        if (m_.groups.empty() && !m_.indices.empty()) m_.groups.push_back({"", 0, 0});  // faces before it
        close_group();
        m_.groups.push_back({std::string(name), m_.indices.size(), 0});
    }

    static constexpr std::size_t npos_offset = ~std::size_t(0);
    const std::string& file_;
    std::size_t total_ = 0, offset_ = 0;
    std::size_t v_since_ = npos_offset, vn_since_ = npos_offset, vt_since_ = npos_offset, f_since_ = npos_offset;
    std::size_t line_ = 0, form_line_ = 0;
    bool named_groups_ = false;
    fields f_;
    obj_mesh<T> m_;
    corner_map<typename obj_mesh<T>::corner> map_;
};

}  // namespace

template <class T>
obj_mesh<T> read_obj(byte_source& in, const std::string& file) {
    reader<T> r(file, in.size_hint());
    // A fixed buffer: lines are at most obj_max_line bytes, so a chunk plus the carried-over
    // part of a line always fits.
    constexpr std::size_t chunk = 1u << 20;
    const std::unique_ptr<char[]> buf(new char[chunk + obj_max_line + 2]);  // not zeroed: always written first
    std::size_t have = 0, line_no = 0, base = 0;  // base: the input offset of buf[0]
    bool eof = false;
    while (!eof || have > 0) {
        if (!eof) {
            const std::size_t got = in.read(buf.get() + have, chunk);
            if (got == 0) eof = true;
            have += got;
        }
        std::size_t pos = 0;
        for (;;) {
            const char* nl = static_cast<const char*>(std::memchr(buf.get() + pos, '\n', have - pos));
            std::size_t end;
            if (nl) {
                end = static_cast<std::size_t>(nl - buf.get());
            } else if (eof) {
                if (pos == have) break;
                end = have;  // the last line has no newline
            } else {
                break;
            }
            ++line_no;
            if (end - pos > obj_max_line)
                fail(file, line_no, "line longer than " + std::to_string(obj_max_line) + " bytes");
            r.line(std::string_view(buf.get() + pos, end - pos), line_no, base + pos);
            pos = end + 1;
            if (pos > have) pos = have;
        }
        // Keep the unfinished line; it must be short.
        const std::size_t rest = have - pos;
        if (rest > obj_max_line) fail(file, line_no + 1, "line longer than " + std::to_string(obj_max_line) + " bytes");
        std::memmove(buf.get(), buf.get() + pos, rest);
        base += pos;
        have = rest;
        if (eof && pos == 0 && rest == 0) break;
    }
    return r.finish();
}

template obj_mesh<float> read_obj<float>(byte_source&, const std::string&);
template obj_mesh<double> read_obj<double>(byte_source&, const std::string&);

}  // namespace cxform_bake
