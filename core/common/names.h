// The rules for names in a mechanism, and how untrusted text is shown in messages.
//
// A name of a part (link, chassis joint, carrier point, damper) is an identifier: 1 to 64 bytes
// of ASCII letters, digits, '_' and '-'. It becomes part of joint ids ("link.joint", so no dots),
// CSV columns ("lower_arm.front_x_mm"), YAML keys and plot labels, and these rules keep each of
// them unambiguous. The mechanism's name is free text for people: 1 to 128 bytes of valid UTF-8
// without control characters (C0, DEL, C1, line and paragraph separators, bidirectional
// overrides). Every writer still quotes names in its format's own way; these rules are the first
// of two defences, not the only one.
#pragma once

#include <string>
#include <string_view>

namespace suspopt {

// Empty when `name` is a valid part name, else why not ("contains '.' ...").
std::string PartNameProblem(std::string_view name);

// Empty when `name` is a valid mechanism name, else why not.
std::string MechanismNameProblem(std::string_view name);

// Empty when `text` is 1 to `max_bytes` bytes of valid UTF-8 without control characters (the
// mechanism name's rule, for other free text such as a study's problem names); else why not,
// naming it `what` ("the problem name is empty").
std::string TextProblem(std::string_view text, std::string_view what, std::size_t max_bytes);

// `text` for a terminal or a one-line report: control characters and bytes that are not UTF-8 as
// \n, \t, \xHH; cut after `max_bytes` bytes of `text` with "...". Never lets text end a line,
// move the cursor or reorder what follows.
std::string Printable(std::string_view text, std::size_t max_bytes);

// Printable(text, 60) between single quotes: untrusted text inside an error message.
std::string Quoted(std::string_view text);

// `text` with every control character replaced by '?': for text that must stay on one line of a
// format without an escape syntax (a YAML or gnuplot comment).
std::string OneLine(std::string_view text);

}  // namespace suspopt
