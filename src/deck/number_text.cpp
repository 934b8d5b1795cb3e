// Numbers written for fixed-format cards. Fixed columns rather than free format with full-
// precision numbers: the LS-DYNA manual lets a comma-separated number have no more characters
// than its fixed field, so 10 characters is what any LS-DYNA reads; each number is written in the
// form that reads back closest (Fortran's exponent without the letter, "1.234567-5", gains a digit
// where needed). Ten columns hold 7 significant digits (<= 5e-7 relative) when the exponent has
// one digit, 6 (<= 5e-6) when it has two.
#include "deck/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "deck/fortran_number.hpp"

namespace crater::deck {
namespace {

constexpr std::size_t kWidth = 10;

struct Candidate {
  std::string text;
  int form;  // readability: 0 decimal, 1 decimal without its leading 0, 2 "1.5e-5", 3 Fortran "1.5-5"
  double error = 0;
};

std::string printf_text(const char* fmt, int prec, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, prec, v);
  return buf;
}

// "%.*e" text "m.mmme-05" as "m.mmme-5" (with_letter) or "m.mmm-5" (Fortran, sign required).
std::string compact_exponent(const std::string& s, bool with_letter) {
  const auto e = s.find('e');
  const char sign = s[e + 1];
  std::size_t d = e + 2;
  while (d + 1 < s.size() && s[d] == '0') ++d;
  const std::string exp = s.substr(d);
  if (with_letter) return s.substr(0, e) + "e" + (sign == '-' ? "-" : "") + exp;
  return s.substr(0, e) + sign + exp;
}

// "%.*f" text without trailing zeros, keeping the '.' that marks a real ("100.", "0.05").
std::string trim_zeros(std::string s) {
  if (s.find('.') == std::string::npos) return s + ".";
  while (s.back() == '0') s.pop_back();
  return s;
}

// Every way of writing v that a fixed-format reader takes, each with its read-back error.
std::vector<Candidate> candidates(double v) {
  std::vector<Candidate> out;
  for (int p = 0; p <= 9; ++p) {
    const std::string f = trim_zeros(printf_text("%.*f", p, v)), e = printf_text("%.*e", p, v);
    out.push_back({f, 0});
    if (f.rfind("0.", 0) == 0) out.push_back({f.substr(1), 1});
    if (f.rfind("-0.", 0) == 0) out.push_back({"-" + f.substr(2), 1});
    out.push_back({compact_exponent(e, true), 2});
    out.push_back({compact_exponent(e, false), 3});
  }
  for (auto& c : out) c.error = std::fabs(parse_fortran_real(c.text).value_or(NAN) - v);
  return out;
}

// The closest candidate of at most `width` characters; among equally close ones the most
// readable, then the shortest.
const Candidate* closest(const std::vector<Candidate>& all, std::size_t width) {
  const Candidate* best = nullptr;
  for (const auto& c : all) {
    if (c.text.size() > width || std::isnan(c.error)) continue;
    if (!best || c.error < best->error ||
        (c.error == best->error && (c.form < best->form || (c.form == best->form && c.text.size() < best->text.size()))))
      best = &c;
  }
  return best;
}

}  // namespace

// Nine characters leave a blank column between fields, which a user editing the card needs to
// see them; the tenth is used only where nine would lose more than 5e-7 of the value.
std::string card_number(double v) {
  if (v == 0) return "0.";
  const auto all = candidates(v);
  const Candidate* nine = closest(all, kWidth - 1);
  if (nine && nine->error <= 5e-7 * std::fabs(v)) return nine->text;
  return closest(all, kWidth)->text;
}

std::string g_text(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string e16(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%16.9e", v == 0 ? 0.0 : v);
  return buf;
}

}  // namespace crater::deck
