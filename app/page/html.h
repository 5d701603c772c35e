#pragma once

#include <string>

namespace lander::page {

// text for HTML element content and attribute values
std::string Escape(const std::string& text);

// RFC 4648 base64 of bytes
std::string Base64(const std::string& bytes);

// "data:MIME;base64,..." for an img src, so a page needs no file beside it
std::string DataUri(const std::string& mime, const std::string& bytes);

// the MIME type of an image file by its extension (.png, .svg, .jpg); throws
// std::invalid_argument for another
std::string ImageMime(const std::string& file_name);

// the style sheet both pages use (inline in a <style> element)
const char* StyleSheet();

}  // namespace lander::page
