// The explicit *MAT_CSCM block for a parameter set, in LS-DYNA's fixed 10-column layout.
// Each number is deck::card_number's (deck/number_text.hpp): 7 significant digits, 6 where the
// exponent has two digits (UNITS 4's G, K, THETA1, THETA2 in Pa and UNITS 3's D2 in 1/psi^2).
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "deck/number_text.hpp"
#include "materials/cscm/cscm_generate.hpp"

namespace crater::materials::cscm {

namespace {
constexpr std::size_t kWidth = 10;
}  // namespace

std::string cscm_card_text(const CscmParameters& p, long long mid) {
  std::string out = "*MAT_CSCM\n";
  // A card: its "$#" line of lower-case field names over the values, as LS-PrePost writes it.
  auto card = [&](const std::vector<const char*>& names, const std::vector<std::string>& values) {
    std::string head = "$#", line;
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::string lower(names[i]);
      for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      head += std::string(std::max<std::size_t>(1, (i == 0 ? kWidth - 2 : kWidth) - lower.size()), ' ') + lower;
      line += std::string(kWidth - std::min(kWidth, values[i].size()), ' ') + values[i];
    }
    out += head + "\n" + line + "\n";
  };
  auto integer = [](long long v) { return std::to_string(v); };

  card({"MID", "RO", "NPLOT", "INCRE", "IRATE", "ERODE", "RECOV", "ITRETRC"},
       {integer(mid), card_number(p.ro), integer(p.nplot), card_number(p.incre), integer(p.irate),
        card_number(p.erode), card_number(p.recov), integer(p.itretrc)});
  card({"PRED"}, {card_number(p.pred)});
  // Cards 3-7 from the one field table, so that the writer and the units agree on the order.
  const auto& fields = generated_fields();
  for (std::size_t i = 0; i < fields.size();) {
    std::vector<const char*> names;
    std::vector<std::string> values;
    const int number = fields[i].card;
    for (; i < fields.size() && fields[i].card == number; ++i) {
      names.push_back(fields[i].name);
      values.push_back(card_number(p.*fields[i].member));
    }
    card(names, values);
  }
  return out;
}

}  // namespace crater::materials::cscm
