// cxform-bake — command line: bakes a cxform transform expression (and optionally a mesh: OBJ or
// glTF) into C, C++, JSON or binary data, with the bits the compiler would produce.
// Distributed under the Boost Software License, Version 1.0.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// First cxform include of this translation unit: evaluate.hpp defines CXFORM_ASSERT_HANDLER,
// so cxform::detail::precondition_failed is the same inline function in every unit of the tool
// (main.cpp used to see cxform's default handler: two definitions of one inline function, ODR).
#include "evaluate.hpp"

#include "core.hpp"
#include "expression.hpp"
#include "obj.hpp"

namespace {

constexpr int exit_ok = 0, exit_bad_input = 1, exit_usage = 2;
constexpr std::size_t max_expression_file = 1u << 20;  // an expression is at most 4096 bytes anyway

const char* const help_text =
    R"(Usage: cxform-bake [OPTIONS] EXPRESSION
Bakes a cxform transform into source code with exact constants, evaluated by the same constexpr
code the C++ compiler runs, so the bits equal what `constexpr` gives.

EXPRESSION composes 3D transforms with '*' in the row-vector convention (v' = v M): the left
factor applies first. Functions (cxform's names):
  rotation(axis(x, y, z), ANGLE)  rotation_x(ANGLE)  rotation_y(ANGLE)  rotation_z(ANGLE)
  scale(kx, ky, kz)  scale(k)  scale(axis(x, y, z), k)
  projection(axis(...))  reflection(axis(...))  projection_xy() _xz() _yz()  reflection_xy() _xz() _yz()
  shear_xy(s, t)  shear_xz(s, t)  shear_yz(s, t)
  translation(x, y, z)  translation(axis(x, y, z))  identity()  inverse(T)  rigid_inverse(T)
  axis(x, y, z) / vec(x, y, z)  normalize(axis(...))
Orientation (<cxform/quat.hpp>, <cxform/euler.hpp>), composable with the above:
  quat(w, x, y, z) (unit; normalize(quat(...)))  slerp(QUAT, QUAT, t)
  heading_pitch_bank(h, p, b) (object-to-upright)  upright_to_object(h, p, b)
  euler_intrinsic_ABC(a1, a2, a3)  euler_extrinsic_ABC(a1, a2, a3): the library's orders
    intrinsic_ABC / extrinsic_ABC, ABC = xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz
Camera (<cxform/view.hpp>, <cxform/perspective.hpp>):
  look_at_rh(axis(eye), axis(target), axis(up))  look_at_lh(...)
  perspective(FOV_Y, aspect, near, far[, CONVENTION])  perspective_infinite(FOV_Y, aspect, near[, C])
  CONVENTION: opengl (default, z in [-1, 1]), direct3d, vulkan, metal (z in [0, 1]), reversed(C)
  A perspective makes the result a general 4x4 (look_at_rh(...) * perspective(...) is the
  view-projection matrix); it cannot bake a mesh.
ANGLE: 30deg, 30_deg, 0.5rad, 0.25turn, degrees(x), radians(x), turns(x) (no space, no '°').
Axes and normals must be unit length (write normalize(axis(1, 1, 0)) otherwise).

Options:
  -t, --type TYPE        float (default), double, q15 or q31 (fixed point via cxform::cast:
                         round to nearest, 1.0 saturates to the maximum, |x| > 1 is an error)
  -f, --format FORMAT    c (default: C header, hex-float literals), cpp (C++ constexpr header
                         with cxform types; -DCXFORM_BAKE_VERIFY makes it check itself against
                         the compiler's evaluation), json, or bin (big meshes: -o NAME.h
                         writes NAME.h declaring the symbols, NAME.bin with the data and
                         NAME.S placing it with .incbin; compile NAME.S with your sources)
  -n, --name NAME        symbol name (a C identifier, not a keyword; default cxform_baked)
  -m, --mesh FILE        a mesh to transform and bake: Wavefront OBJ (.obj, or '-' for standard
                         input) or glTF 2.0 (.gltf with its .bin, or .glb); indexed triangles:
                         deduplicated vertices (NAME_positions, NAME_normals, NAME_uvs, the
                         attributes the mesh has) and NAME_indices. Positions are transformed
                         as points, normals by the normal matrix, uvs are copied
      --layout LAYOUT    separate (default: one array per attribute) or interleaved (one
                         struct NAME_vertex per vertex: position, normal, uv)
      --points           an OBJ without faces: positions and normals in file order, no indices
      --per-node         glTF: each node's meshes in the node's own space (default: the
                         scene's world space, every node's TRS / matrix composed)
  -e, --expression-file FILE  read EXPRESSION from FILE ('-' = standard input)
  -o, --output FILE      write to FILE instead of standard output
  -h, --help             show this help and exit
  -V, --version          show the version and exit

Exit status: 0 success, 1 bad input (expression, mesh, file), 2 usage error.
Example:
  cxform-bake 'rotation(axis(0.6, 0.8, 0), 30deg) * scale(2, 2, 1) * translation(1, 0, 0)'
)";


int usage_error(const std::string& msg) {
    std::cerr << "cxform-bake: " << msg << "\nTry 'cxform-bake --help'.\n";
    return exit_usage;
}

// Reads an expression file ('-' = stdin); on failure prints an error naming it and returns false.
bool read_expression_file(const std::string& file, std::string& out) {
    std::FILE* f = file == "-" ? stdin : std::fopen(file.c_str(), "rb");
    const std::string shown = file == "-" ? "<stdin>" : file;
    if (!f) {
        std::cerr << "cxform-bake: " << shown << ": error: cannot open: " << std::strerror(errno) << "\n";
        return false;
    }
    char buf[65536];
    std::size_t n;
    bool ok = true;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
        out.append(buf, n);
        if (out.size() > max_expression_file) {
            ok = false;
            break;
        }
    }
    if (std::ferror(f)) ok = false;
    if (f != stdin) std::fclose(f);
    if (!ok) std::cerr << "cxform-bake: " << shown << ": error: cannot read (or it exceeds 1 MiB)\n";
    return ok;
}

// Writes `pieces`, one after the other, to `path` through a temporary file renamed into place, so
// a failed or interrupted bake never leaves a truncated output for a build to pick up. Prints the
// error and returns false.
bool write_file(const std::string& path, const std::vector<std::string_view>& pieces) {
    // Only a regular file (or a new one) is replaced through a temporary: /dev/full, a pipe or a
    // terminal is written directly.
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    const bool direct = !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st);
    const std::string tmp = direct ? path : path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) {
        std::cerr << "cxform-bake: " << path << ": error: cannot open for writing: " << std::strerror(errno) << "\n";
        return false;
    }
    errno = 0;
    bool wrote = true;
    for (const std::string_view piece : pieces)
        if (!(wrote = std::fwrite(piece.data(), 1, piece.size(), f) == piece.size())) break;
    const int werr = errno;
    // Closing flushes the buffer: a full disk (or /dev/full) only shows up there.
    const bool closed = std::fclose(f) == 0;
    const int err = werr ? werr : errno;
    if (!wrote || !closed) {
        std::cerr << "cxform-bake: " << path << ": error: write failed"
                  << (err ? std::string(": ") + std::strerror(err) : std::string()) << "\n";
        if (!direct) std::remove(tmp.c_str());
        return false;
    }
    if (!direct && std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::cerr << "cxform-bake: " << path << ": error: cannot replace: " << std::strerror(errno) << "\n";
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

bool write_file(const std::string& path, const std::string& text) {
    return write_file(path, std::vector<std::string_view>{text});
}

bool ends_with(std::string_view s, std::string_view suffix) {
    if (s.size() < suffix.size()) return false;
    for (std::size_t i = 0; i < suffix.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
    return true;
}

void print_error(const cxform_bake::input_error& e, const std::string& expression, const std::string& expr_source) {
    using cxform_bake::input_error;
    if (!e.file.empty()) {
        std::cerr << "cxform-bake: " << e.file;
        if (e.line) std::cerr << ':' << e.line;
        std::cerr << ": error: " << e.what() << "\n";
    } else if (e.column != input_error::npos) {
        // e.column is a byte offset into the whole text: an expression file may span lines.
        const std::size_t at = std::min(e.column, expression.size());
        const std::size_t begin = at == 0 ? 0 : expression.rfind('\n', at - 1) + 1;  // npos + 1 == 0
        std::size_t end = expression.find('\n', at);
        if (end == std::string::npos) end = expression.size();
        const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                         expression.begin(), expression.begin() + static_cast<std::ptrdiff_t>(begin), '\n'));
        std::cerr << "cxform-bake: " << expr_source << ':' << line << ':' << e.column - begin + 1
                  << ": error: " << e.what() << "\n"
                  << cxform_bake::caret_line(std::string_view(expression).substr(begin, end - begin), e.column - begin)
                  << "\n";
    } else {
        std::cerr << "cxform-bake: " << expr_source << ": error: " << e.what() << "\n";
    }
}

}  // namespace

static int run_cli(int argc, char** argv) {
    using namespace cxform_bake;
    std::vector<std::string> positional;
    std::string type = "float", format = "c", layout = "separate", name = "cxform_baked";
    std::string expression_file, mesh_file, output_file;
    bool help = false, version = false, points = false, per_node = false;

    CLI::App app("cxform-bake", "cxform-bake");
    app.set_help_flag();  // the tool's own help text (help_text), printed below
    app.add_flag("-h,--help", help);
    app.add_flag("-V,--version", version);
    auto* o_type = app.add_option("-t,--type", type);
    auto* o_format = app.add_option("-f,--format", format);
    auto* o_name = app.add_option("-n,--name", name);
    auto* o_mesh = app.add_option("-m,--mesh", mesh_file);
    auto* o_expr = app.add_option("-e,--expression-file", expression_file);
    auto* o_out = app.add_option("-o,--output", output_file);
    auto* o_layout = app.add_option("--layout", layout);
    app.add_flag("--points", points);
    app.add_flag("--per-node", per_node);
    app.add_option("expression", positional);
    app.allow_extras();  // reported below, in the tool's words
    // An empty file name is a usage error, not "option not given" (CLI11 would take the next
    // argument as the value of a bare `--mesh=`).
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        if (a == "--") break;
        for (const char* o : {"--mesh=", "--output=", "--expression-file="})
            if (a == o) return usage_error("option " + std::string(a.substr(0, a.size() - 1)) + " needs a file, not an empty name");
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ArgumentMismatch& e) {
        // "--type: 1 required TEXT missing": the option before the colon needs a value.
        std::string what = e.what();
        const std::string opt = what.substr(0, what.find(':'));
        return usage_error("option " + opt + " needs a value");
    } catch (const CLI::ParseError& e) {
        return usage_error(e.what());
    }
    if (help) {
        std::cout << help_text;
        return exit_ok;
    }
    if (version) {
        std::cout << "cxform-bake " << CXFORM_VERSION_MAJOR << '.' << CXFORM_VERSION_MINOR << '.'
                  << CXFORM_VERSION_PATCH << "\n";
        return exit_ok;
    }
    for (const auto& x : app.remaining()) {
        if (x.size() > 1 && x[0] == '-' && !(x[1] >= '0' && x[1] <= '9')) return usage_error("unknown option '" + x + "'");
        positional.push_back(x);
    }
    if (positional.size() > 1) return usage_error("more than one expression given (quote it: 'a * b')");

    options opt;
    if (type == "float") opt.type = element_type::f32;
    else if (type == "double") opt.type = element_type::f64;
    else if (type == "q15") opt.type = element_type::q15;
    else if (type == "q31") opt.type = element_type::q31;
    else return usage_error("unknown type '" + type + "' (float, double, q15, q31)");
    if (format == "c") opt.format = output_format::c;
    else if (format == "cpp" || format == "c++") opt.format = output_format::cpp;
    else if (format == "json") opt.format = output_format::json;
    else if (format == "bin") opt.format = output_format::bin;
    else return usage_error("unknown format '" + format + "' (c, cpp, json, bin)");
    if (layout == "separate") opt.layout = mesh_layout::separate;
    else if (layout == "interleaved") opt.layout = mesh_layout::interleaved;
    else return usage_error("unknown layout '" + layout + "' (separate, interleaved)");
    if (o_name->count()) {
        if (is_keyword(name)) return usage_error("--name '" + name + "' is a C or C++ keyword: it cannot name a symbol");
        if (!is_c_identifier(name))
            return usage_error("--name '" + name + "' " +
                               (is_reserved_name(name) ? "is reserved: the generated header includes or relies on that name"
                                                       : "is not a C identifier"));
    }
    opt.name = name;
    opt.points = points;
    opt.per_node = per_node;
    for (auto* o : {o_mesh, o_expr, o_out})
        if (o->count() && (o == o_mesh ? mesh_file : o == o_expr ? expression_file : output_file).empty())
            return usage_error("option --" + o->get_lnames().front() + " needs a file, not an empty name");
    (void)o_type;
    (void)o_format;
    (void)o_layout;
    const bool have_expression = !positional.empty();
    if (have_expression && !expression_file.empty())
        return usage_error("give the expression either as an argument or with --expression-file, not both");
    if (!have_expression && expression_file.empty()) return usage_error("no expression given");
    if (expression_file == "-" && mesh_file == "-")
        return usage_error("the expression and the mesh cannot both come from standard input");
    if (opt.format == output_format::bin && output_file.empty())
        return usage_error("--format bin writes three files: give the header's path with -o NAME.h");
    if (opt.points && mesh_file.empty()) return usage_error("--points needs a --mesh");
    const bool gltf = ends_with(mesh_file, ".gltf") || ends_with(mesh_file, ".glb");
    if (opt.points && gltf) return usage_error("--points applies to OBJ meshes (a glTF scene is always indexed)");
    if (opt.per_node && !gltf) return usage_error("--per-node applies to glTF meshes (.gltf, .glb)");

    std::string expression = have_expression ? positional[0] : std::string();
    std::string expr_source = "expression";
    if (!expression_file.empty()) {
        if (!read_expression_file(expression_file, expression)) return exit_bad_input;
        while (!expression.empty() && (expression.back() == '\n' || expression.back() == '\r')) expression.pop_back();
        expr_source = expression_file == "-" ? "<stdin>" : expression_file;
    }

    // The mesh streams from its file: no size limit, no copy of its text.
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> mesh_fp(nullptr, std::fclose);
    std::unique_ptr<file_source> source;
    mesh_input mesh;
    if (!mesh_file.empty()) {
        mesh.file = mesh_file == "-" ? "<stdin>" : mesh_file;
        mesh.kind = gltf ? mesh_kind::gltf : mesh_kind::obj;
        std::FILE* f = stdin;
        if (mesh_file != "-") {
            f = std::fopen(mesh_file.c_str(), "rb");
            if (!f) {
                std::cerr << "cxform-bake: " << mesh_file << ": error: cannot open: " << std::strerror(errno) << "\n";
                return exit_bad_input;
            }
            mesh_fp.reset(f);
        }
        source = std::make_unique<file_source>(f, mesh.file);
        mesh.source = source.get();
    }
    // bin: -o NAME.h also writes NAME.bin and NAME.S beside it.
    std::string stem = output_file;
    for (const char* ext : {".h", ".hpp", ".hh", ".hxx"})
        if (ends_with(stem, ext)) {
            stem.resize(stem.size() - std::strlen(ext));
            break;
        }
    std::string data_path;
    if (opt.format == output_format::bin) {
        std::error_code ec;
        const auto abs = std::filesystem::absolute(stem + ".bin", ec);
        data_path = ec ? stem + ".bin" : abs.lexically_normal().string();
    }
    bake_output out;
    std::string warnings;
    try {
        out = bake(opt, expression, mesh_file.empty() ? nullptr : &mesh, warnings, data_path);
    } catch (const input_error& e) {
        std::cerr << warnings;
        print_error(e, expression, expr_source);
        return exit_bad_input;
    }
    std::cerr << warnings;
    if (opt.format == output_format::bin) {
        // The data first, the header last: a build that sees the new header sees the new data.
        if (!write_file(stem + ".bin", out.data) || !write_file(stem + ".S", out.assembly) ||
            !write_file(output_file, out.header))
            return exit_bad_input;
        return exit_ok;
    }
    if (output_file.empty()) {
        std::cout << out.text;
        std::cout.flush();
        if (!std::cout) {
            std::cerr << "cxform-bake: <stdout>: error: write failed\n";
            return exit_bad_input;
        }
        return exit_ok;
    }
    return write_file(output_file, out.text) ? exit_ok : exit_bad_input;
}

// Anything but input_error escaping (std::bad_alloc, a library exception) is a bug in the tool,
// reported as such with exit status 1, never an uncaught-exception abort.
int main(int argc, char** argv) {
#if defined(__GLIBC__)
    // A big mesh grows vectors of tens of MB: keep them on the heap (glibc's largest mmap
    // threshold) and freed memory mapped, so each regrowth reuses pages instead of faulting in
    // fresh ones (measured on a 1M-vertex bake: 0.2 s less system time, 10 MB less peak).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 64 << 20);
#endif
    try {
        return run_cli(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "cxform-bake: internal error: " << e.what() << " (please report this input)\n";
    } catch (...) {
        std::cerr << "cxform-bake: internal error: unknown exception (please report this input)\n";
    }
    return exit_bad_input;
}
