// cxform-bake — the transform expression language: lexer and parser (no evaluation).
// Distributed under the Boost Software License, Version 1.0.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cxform_bake {

/// A user-facing error: bad input, never a bug. `column` (0-based byte offset into the
/// expression) is set when the error points at a place in the expression; `file` and `line` when
/// it comes from a file.
struct input_error : std::runtime_error {
    std::size_t column = npos;
    std::string file;
    std::size_t line = 0;
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);

    explicit input_error(const std::string& message, std::size_t col = npos)
        : std::runtime_error(message), column(col) {}
};

/// One node of a parsed expression.
struct node {
    enum class kind { number, call, product, negate, name };
    kind k = kind::number;
    std::size_t column = 0;  ///< where the node starts in the expression
    std::string text;        ///< number: its spelling; call, name: the function or constant name
    std::size_t after = 0;   ///< name: where the token after it starts (for "expected '('")
    std::string unit;        ///< number: "" or deg / rad / turn
    std::vector<std::unique_ptr<node>> children;  ///< call: arguments; product: factors; negate: 1
};

/// Limits that keep hostile input cheap: an expression longer than max_length bytes or nested
/// deeper than max_depth is rejected before anything else.
inline constexpr std::size_t max_length = 4096;
inline constexpr std::size_t max_depth = 64;

/// Parses `text` (grammar: product := unary ('*' unary)*; unary := '-' unary | primary;
/// primary := number [unit] | name '(' [product (',' product)*] ')' | name | '(' product ')').
/// A bare name (no parentheses) is a constant such as a clip convention (`opengl`); the
/// evaluator rejects any other with "expected '(' after ...".
/// Throws input_error with the column of the offending token.
[[nodiscard]] std::unique_ptr<node> parse(std::string_view text);

/// `expression` on one line and a caret under `column`, for error messages.
[[nodiscard]] std::string caret_line(std::string_view expression, std::size_t column);

}  // namespace cxform_bake
