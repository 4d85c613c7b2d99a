// SPDX-License-Identifier: MIT
#include "glsl_signatures.h"

#include <cctype>
#include <cstdlib>
#include <sstream>

namespace illum::test {
namespace {

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::string withoutComments(const std::string& source) {
  std::string out;
  out.reserve(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (source.compare(i, 2, "//") == 0) {
      while (i < source.size() && source[i] != '\n') ++i;
      out += '\n';
    } else if (source.compare(i, 2, "/*") == 0) {
      const std::size_t end = source.find("*/", i + 2);
      i = end == std::string::npos ? source.size() : end + 1;
      out += ' ';
    } else {
      out += source[i];
    }
  }
  return out;
}

// Precision qualifiers say nothing about a function's twin: the C++ is all double.
std::string withoutPrecision(std::string text) {
  for (const char* qualifier : {"highp ", "mediump ", "lowp "})
    for (std::size_t at = text.find(qualifier); at != std::string::npos;
         at = text.find(qualifier, at))
      if (at == 0 || !isIdentifierChar(text[at - 1]))
        text.erase(at, std::char_traits<char>::length(qualifier));
      else
        ++at;
  return text;
}

// Collapses runs of white space to one space and drops it next to & and <>, so that
// "const std::vector<PointLight> &" and "const std::vector<PointLight>&" compare equal.
std::string tidy(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!out.empty() && out.back() != ' ') out += ' ';
      continue;
    }
    if ((c == '&' || c == '>' || c == '<' || c == '[' || c == ']') && !out.empty() &&
        out.back() == ' ')
      out.pop_back();
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  while (!out.empty() && out.front() == ' ') out.erase(out.begin());
  return out;
}

bool isIdentifier(char c) {
  return isIdentifierChar(c);
}

// "out float factor" -> {"out float", "factor"}; "PointLight lights[N]" -> {"PointLight[]",
// "lights"}; "const std::vector<PointLight>& lights" -> {"const std::vector<PointLight>&", ...}.
Parameter parameterOf(std::string text) {
  text = tidy(text.substr(0, text.find('=')));  // a C++ default argument is not the type
  std::string array;
  if (const auto open = text.find('['); open != std::string::npos) {
    text.erase(open);
    array = "[]";
  }
  std::size_t start = text.size();
  while (start > 0 && isIdentifier(text[start - 1])) --start;
  return {tidy(text.substr(0, start)) + array, text.substr(start)};
}

// `chunk` is the text before a '{' or ';' at the depth asked for: a function when it reads
// "<return type> <name>(<parameters>)".
bool signatureOf(const std::string& chunk, Signature& signature) {
  const std::string text = tidy(chunk);
  const auto open = text.find('('), close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return false;
  if (text.find('=') < open) return false;  // a variable, not a function
  std::string head = tidy(text.substr(0, open));
  std::size_t nameStart = head.size();
  while (nameStart > 0 && isIdentifier(head[nameStart - 1])) --nameStart;
  if (nameStart == 0 || nameStart == head.size()) return false;
  signature.name = head.substr(nameStart);
  signature.returnType = tidy(head.substr(0, nameStart));
  signature.parameters.clear();
  const std::string list = text.substr(open + 1, close - open - 1);
  int angle = 0;
  std::string current;
  for (char c : list + ",") {
    angle += c == '<' ? 1 : c == '>' ? -1 : 0;
    if (c == ',' && angle == 0) {
      if (!tidy(current).empty()) signature.parameters.push_back(parameterOf(current));
      current.clear();
    } else {
      current += c;
    }
  }
  return true;
}

}  // namespace

std::string cppNameOf(const std::string& glslName) {
  const std::string prefix = "illum";
  if (glslName.size() <= prefix.size() || glslName.compare(0, prefix.size(), prefix) != 0 ||
      !std::isupper(static_cast<unsigned char>(glslName[prefix.size()])))
    return glslName;  // not a library name: reported as having no twin
  std::string name = glslName.substr(prefix.size());
  name[0] = char(std::tolower(static_cast<unsigned char>(name[0])));
  return name;
}

std::vector<Signature> readSignatures(const std::string& source, int depth) {
  const std::string text = withoutPrecision(withoutComments(source));
  std::vector<Signature> signatures;
  int level = 0;
  std::string chunk;
  for (char c : text) {
    if (c == '{' || c == ';' || c == '}') {
      Signature signature;
      if (level == depth && c != '}' && signatureOf(chunk, signature))
        signatures.push_back(signature);
      chunk.clear();
      level += c == '{' ? 1 : c == '}' ? -1 : 0;
      continue;
    }
    if (level == depth) chunk += c;
    // A preprocessor line or an access label ends nothing but must not run into the next one.
    if (c == '\n' && !chunk.empty() && tidy(chunk).rfind('#', 0) == 0) chunk.clear();
  }
  return signatures;
}

std::map<std::string, std::string> readGlslConstants(const std::string& source) {
  std::map<std::string, std::string> constants;
  std::istringstream lines(withoutPrecision(withoutComments(source)));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string keyword, type, name, equals, value;
    if (!(words >> keyword >> type >> name >> equals >> value) || keyword != "const" ||
        equals != "=")
      continue;
    if (!value.empty() && value.back() == ';') value.pop_back();
    constants[name] = value;
  }
  return constants;
}

std::vector<std::string> twinDifferences(const std::string& glsl, const std::string& cppHeader,
                                         const std::map<std::string, double>& cppConstants) {
  // The only places the two languages must spell a type differently. Names never differ.
  static const std::map<std::string, std::string> kCppTypeOf = {
      {"float", "double"},
      {"vec3", "dvec3"},
      {"bool", "bool"},
      {"int", "Lobe"},  // a lobe is an ILLUM_LOBE_* int in GLSL, enum class Lobe in C++
      {"out float", "double&"},
      {"out vec3", "dvec3&"},
      {"IllumLightShape", "const LightShape&"},
      {"IllumLightShape[]", "const std::vector<LightShape>&"},
      {"IllumMaterial", "const MaterialConstants&"},
      {"IllumPointLight[]", "const std::vector<PointLight>&"}};
  const auto cppType = [](const std::string& glslType) {
    const auto found = kCppTypeOf.find(glslType);
    return found == kCppTypeOf.end() ? "<no C++ type for " + glslType + ">" : found->second;
  };

  std::vector<std::string> differences;
  for (const auto& [name, literal] : readGlslConstants(glsl)) {
    const auto twin = cppConstants.find(name);
    if (twin == cppConstants.end()) {
      differences.push_back("constant " + name + ": no C++ twin");
      continue;
    }
    const double value = std::strtod(literal.c_str(), nullptr);
    if (value != twin->second) {
      std::ostringstream line;
      line.precision(17);
      line << "constant " << name << ": " << literal << " in GLSL, " << twin->second << " in C++";
      differences.push_back(line.str());
    }
  }
  for (const auto& [name, value] : cppConstants)
    if (readGlslConstants(glsl).count(name) == 0)
      differences.push_back("constant " + name + ": not in the GLSL");

  std::map<std::string, Signature> cpp;
  for (const Signature& s : readSignatures(cppHeader, 1)) cpp[s.name] = s;
  std::map<std::string, bool> seen;
  for (const Signature& g : readSignatures(glsl, 0)) {
    seen[cppNameOf(g.name)] = true;
    const auto twin = cpp.find(cppNameOf(g.name));
    if (twin == cpp.end()) {
      differences.push_back(g.name + ": no C++ twin");
      continue;
    }
    Signature c = twin->second;
    // The GLSL compiles the model's form in (ILLUM_BLINN_FACTOR_EXACT, ILLUM_SPECULAR_TIMES_NOL);
    // C++ takes it as a last argument instead.
    if (!c.parameters.empty() && c.parameters.back().type == "const ModelForm&")
      c.parameters.pop_back();
    if (cppType(g.returnType) != c.returnType)
      differences.push_back(g.name + ": returns " + g.returnType + " in GLSL, " + c.returnType +
                            " in C++");
    if (g.parameters.size() != c.parameters.size()) {
      differences.push_back(g.name + ": " + std::to_string(g.parameters.size()) +
                            " parameters in GLSL, " + std::to_string(c.parameters.size()) +
                            " in C++");
      continue;
    }
    for (std::size_t i = 0; i < g.parameters.size(); ++i) {
      const Parameter &gp = g.parameters[i], &cp = c.parameters[i];
      const std::string where = g.name + ": parameter " + std::to_string(i + 1) + " is ";
      if (gp.name != cp.name)
        differences.push_back(where + gp.name + " in GLSL, " + cp.name + " in C++");
      else if (cppType(gp.type) != cp.type)
        differences.push_back(where + gp.type + " " + gp.name + " in GLSL, " + cp.type + " " +
                              cp.name + " in C++");
    }
  }
  for (const auto& [name, signature] : cpp)
    if (!seen.count(name))
      differences.push_back(name + ": in C++, not in the GLSL (as illum" +
                            char(std::toupper(static_cast<unsigned char>(name[0]))) +
                            name.substr(1) + ")");
  return differences;
}

}  // namespace illum::test
