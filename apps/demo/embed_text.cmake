# cmake -DIN=<file> -DOUT=<header> -P embed_text.cmake: the file's bytes as
# `inline constexpr char kDemoSceneText[]` (NUL-terminated). A byte array, not
# a string literal: ISO C++ compilers need only support 4095-character literals
# (-Woverlength-strings under -Wpedantic).
file(READ ${IN} _hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," _bytes "${_hex}")
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){24})" "\\1\n" _bytes "${_bytes}")
file(WRITE ${OUT}.tmp "// Generated from ${IN} by apps/demo/embed_text.cmake: do not edit.\n#pragma once\nnamespace horopter::demo {\ninline constexpr char kDemoSceneText[] = {\n${_bytes}0x00};\n}  // namespace horopter::demo\n")
file(RENAME ${OUT}.tmp ${OUT})
