// Text of the localization keys: a value as YAML writes it, what a key accepts as the error
// messages put it, and the key list for docs and `dsloc keys`. Source: dsloc input rules.
#pragma once

#include <string>

#include "core/localizer/localizer_keys.h"

namespace dsloc {

// The YAML scalar of a value: "0.05", "1000", "true", "marching".
std::string FormatKeyValue(const LocalizerKey& k, double v);
// What the key accepts, as error messages put it: "a number in [0, 100]", "an integer in
// [10, 100000]", "a finite number > 0", "true or false", "one of {exact, marching}".
std::string DescribeKeyRange(const LocalizerKey& k);
// Empty when `v` is a valid value (a sweep's number) of `k`, else what is expected; a choice and
// a bool are given by index there ("an index in [0, 3] (0 exact, 1 marching, ...)", "0 or 1").
std::string CheckKeyValue(const LocalizerKey& k, double v);

// The key list as a Markdown table (scenarios/README.md holds it verbatim).
std::string LocalizerKeysMarkdown();
// The key list as aligned text columns (name, type, range, default, doc), for `dsloc keys`.
std::string LocalizerKeysText();

}  // namespace dsloc
