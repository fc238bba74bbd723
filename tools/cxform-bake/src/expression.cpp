// cxform-bake — lexer and recursive-descent parser of transform expressions.
// Distributed under the Boost Software License, Version 1.0.
#include "expression.hpp"

#include <cctype>

namespace cxform_bake {
namespace {

struct token {
    enum class kind { number, name, lparen, rparen, comma, star, minus, plus, end };
    kind k = kind::end;
    std::size_t column = 0;
    std::string text;
    std::string unit;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string describe(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) return std::string("'") + c + "'";
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[u >> 4] + hex[u & 15];
}

class lexer {
public:
    explicit lexer(std::string_view s) : s_(s) {}

    token next() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
        token t;
        t.column = i_;
        if (i_ >= s_.size()) return t;
        const char c = s_[i_];
        switch (c) {
            case '(': ++i_; t.k = token::kind::lparen; return t;
            case ')': ++i_; t.k = token::kind::rparen; return t;
            case ',': ++i_; t.k = token::kind::comma; return t;
            case '*': ++i_; t.k = token::kind::star; return t;
            case '-': ++i_; t.k = token::kind::minus; return t;
            case '+': ++i_; t.k = token::kind::plus; return t;
            default: break;
        }
        if (is_digit(c) || (c == '.' && i_ + 1 < s_.size() && is_digit(s_[i_ + 1]))) return number(t);
        if (c == '\xc2' && i_ + 1 < s_.size() && s_[i_ + 1] == '\xb0') {
            // "90°": name the number in the hint when it is right before the sign.
            std::size_t e = i_;
            while (e > 0 && s_[e - 1] == ' ') --e;
            std::size_t b = e;
            while (b > 0 && (is_digit(s_[b - 1]) || s_[b - 1] == '.')) --b;
            const std::string num = b < e ? std::string(s_.substr(b, e - b)) : "90";
            throw input_error("'\u00b0' is not part of the syntax: write " + num + "deg (or " + num + "_deg)", i_);
        }
        if (c == '\xc3' && i_ + 1 < s_.size() && s_[i_ + 1] == '\x97')
            throw input_error("'\u00d7' is not part of the syntax: write '*' to compose transforms", i_);
        if (is_name_start(c)) {
            const std::size_t b = i_;
            while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
            t.k = token::kind::name;
            t.text = std::string(s_.substr(b, i_ - b));
            return t;
        }
        throw input_error("unexpected " + describe(c), i_);
    }

private:
    token number(token t) {
        const std::size_t b = i_;
        while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
        if (i_ < s_.size() && s_[i_] == '.') {
            ++i_;
            while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            std::size_t j = i_ + 1;
            if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
            if (j < s_.size() && is_digit(s_[j])) {
                i_ = j;
                while (i_ < s_.size() && is_digit(s_[i_])) ++i_;
            } else {
                throw input_error("malformed exponent in number", i_);
            }
        }
        t.k = token::kind::number;
        t.text = std::string(s_.substr(b, i_ - b));
        // A unit written right after the number: 30deg, 30_deg, 0.5rad, 0.25turn.
        if (i_ < s_.size() && is_name_start(s_[i_])) {
            const std::size_t ub = i_;
            while (i_ < s_.size() && is_name_char(s_[i_])) ++i_;
            std::string u(s_.substr(ub, i_ - ub));
            if (!u.empty() && u[0] == '_') u.erase(0, 1);
            if (u == "deg" || u == "degree" || u == "degrees") {
                t.unit = "deg";
            } else if (u == "rad" || u == "radian" || u == "radians") {
                t.unit = "rad";
            } else if (u == "turn" || u == "turns") {
                t.unit = "turn";
            } else {
                throw input_error("unknown unit '" + u + "' (use deg, rad or turn)", ub);
            }
        } else {
            // "90 deg": a unit after a space is a frequent slip; say how to write it.
            std::size_t j = i_;
            while (j < s_.size() && (s_[j] == ' ' || s_[j] == '\t')) ++j;
            const std::size_t ub = j;
            while (j < s_.size() && is_name_char(s_[j])) ++j;
            const std::string_view u = s_.substr(ub, j - ub);
            if (j > i_ && ub > i_ && (u == "deg" || u == "rad" || u == "turn" || u == "degrees" || u == "radians" ||
                                      u == "turns" || u == "degree" || u == "radian"))
                throw input_error("no space between a number and its unit: write " + t.text + std::string(u) +
                                      " (or " + t.text + "_" + std::string(u) + ")",
                                  ub);
        }
        return t;
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

class parser {
public:
    explicit parser(std::string_view s) : lex_(s) { advance(); }

    std::unique_ptr<node> parse_all() {
        if (cur_.k == token::kind::end) throw input_error("empty expression", cur_.column);
        auto n = product(0);
        if (cur_.k != token::kind::end) {
            if (cur_.k == token::kind::rparen) throw input_error("unbalanced ')'", cur_.column);
            throw input_error("expected '*' between transforms", cur_.column);
        }
        return n;
    }

private:
    void advance() { cur_ = lex_.next(); }

    std::unique_ptr<node> product(std::size_t depth) {
        auto first = unary(depth);
        if (cur_.k != token::kind::star) return first;
        auto p = std::make_unique<node>();
        p->k = node::kind::product;
        p->column = first->column;
        p->children.push_back(std::move(first));
        while (cur_.k == token::kind::star) {
            advance();
            p->children.push_back(unary(depth));
        }
        return p;
    }

    std::unique_ptr<node> unary(std::size_t depth) {
        if (depth > max_depth) throw input_error("expression nested too deeply", cur_.column);
        if (cur_.k == token::kind::minus || cur_.k == token::kind::plus) {
            const bool minus = cur_.k == token::kind::minus;
            const std::size_t col = cur_.column;
            advance();
            auto operand = unary(depth + 1);
            if (!minus) return operand;
            auto n = std::make_unique<node>();
            n->k = node::kind::negate;
            n->column = col;
            n->children.push_back(std::move(operand));
            return n;
        }
        return primary(depth);
    }

    std::unique_ptr<node> primary(std::size_t depth) {
        switch (cur_.k) {
            case token::kind::number: {
                auto n = std::make_unique<node>();
                n->k = node::kind::number;
                n->column = cur_.column;
                n->text = cur_.text;
                n->unit = cur_.unit;
                advance();
                return n;
            }
            case token::kind::lparen: {
                const std::size_t open = cur_.column;
                advance();
                auto inner = product(depth + 1);
                if (cur_.k != token::kind::rparen)
                    throw input_error("expected ')' to close the '(' at column " + std::to_string(open + 1),
                                      cur_.column);
                advance();
                return inner;
            }
            case token::kind::name: {
                auto n = std::make_unique<node>();
                n->k = node::kind::call;
                n->column = cur_.column;
                n->text = cur_.text;
                if (n->text == "nan" || n->text == "NaN" || n->text == "NAN" || n->text == "inf" ||
                    n->text == "infinity" || n->text == "INF")
                    throw input_error("'" + n->text + "' is not allowed: every value must be a finite number",
                                      cur_.column);
                advance();
                if (cur_.k != token::kind::lparen) {
                    // A constant (opengl, direct3d, ...): the evaluator decides whether it is one.
                    n->k = node::kind::name;
                    n->after = cur_.column;
                    return n;
                }
                const std::size_t open = cur_.column;
                advance();
                if (cur_.k == token::kind::rparen) {
                    advance();
                    return n;
                }
                for (;;) {
                    n->children.push_back(product(depth + 1));
                    if (cur_.k == token::kind::comma) {
                        advance();
                        continue;
                    }
                    if (cur_.k == token::kind::rparen) {
                        advance();
                        return n;
                    }
                    if (cur_.k == token::kind::end)
                        throw input_error("missing ')' for the '(' at column " + std::to_string(open + 1),
                                          cur_.column);
                    throw input_error("expected ',' or ')' in the arguments of '" + n->text + "'",
                                      cur_.column);
                }
            }
            case token::kind::end: throw input_error("unexpected end of expression", cur_.column);
            case token::kind::rparen: throw input_error("unexpected ')'", cur_.column);
            case token::kind::comma: throw input_error("unexpected ','", cur_.column);
            case token::kind::star: throw input_error("'*' needs a transform on its left", cur_.column);
            default: throw input_error("unexpected token", cur_.column);
        }
    }

    lexer lex_;
    token cur_;
};

}  // namespace

std::unique_ptr<node> parse(std::string_view text) {
    if (text.size() > max_length)
        throw input_error("expression longer than " + std::to_string(max_length) + " bytes");
    return parser(text).parse_all();
}

std::string caret_line(std::string_view expression, std::size_t column) {
    std::string shown;
    std::size_t caret_col = 0;
    for (std::size_t i = 0; i < expression.size(); ++i) {
        const auto u = static_cast<unsigned char>(expression[i]);
        // Control characters are shown as spaces; UTF-8 continuation bytes take no column, so
        // the caret stays under the offending character on a terminal.
        shown += (u < 0x20 || u == 0x7f) ? ' ' : expression[i];
        if (i < column && (u & 0xc0) != 0x80) ++caret_col;
    }
    return "  " + shown + "\n  " + std::string(caret_col, ' ') + "^";
}

}  // namespace cxform_bake
