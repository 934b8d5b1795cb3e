#pragma once
// Numbers as a keyword writer puts them in fixed-format fields.
#include <string>

namespace crater::deck {

// v as a 10-column field: at most 9 characters (a blank column before it) when they hold v to
// 5e-7, otherwise the 10-character text that reads back closest.
std::string card_number(double v);

// v as printf's %.<digits>g writes it: for messages, summaries and canonical names.
std::string g_text(double v, int digits = 6);

// v in a 16-column field (*NODE's coordinates, *ELEMENT_SPH's mass): 10 significant digits.
std::string e16(double v);

}  // namespace crater::deck
