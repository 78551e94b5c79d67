#include <deal.II/base/exceptions.h>

#include <grainczm/base/exceptions.h>
#include <grainczm/base/parameter_file.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace grainczm
{
  namespace
  {
    // deal.II's own messages carry a header with source file and function;
    // the user needs only the "additional information" part.
    std::string
    user_message(const dealii::ExceptionBase &error)
    {
      std::ostringstream out;
      error.print_info(out);
      std::string message = out.str();
      while (!message.empty() &&
             (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
      std::string        result;
      std::istringstream lines(message);
      std::string        line;
      while (std::getline(lines, line))
        {
          const auto first = line.find_first_not_of(' ');
          if (first == std::string::npos)
            continue;
          result += (result.empty() ? "" : " ") + line.substr(first);
        }
      return result;
    }
  } // namespace

  namespace
  {
    // Appends the lines of @p path to @p text, with `include` lines replaced
    // by the included file's lines (relative to the including file), and
    // remembers where each line came from.
    void
    inline_file(const std::filesystem::path                       &path,
                const std::string                                 &included_by,
                const unsigned int                                 depth,
                std::string                                       &text,
                std::vector<std::pair<std::string, unsigned int>> &origin)
    {
      if (depth > 16)
        throw InputError("The parameter file '" + path.string() +
                         "' is included more than 16 levels deep; do the "
                         "include lines form a cycle?");
      std::ifstream in(path);
      if (!in)
        throw InputError(included_by.empty() ?
                           "Cannot read the parameter file '" + path.string() +
                             "': it does not exist or is not readable." :
                           "The parameter file '" + included_by +
                             "' includes '" + path.string() +
                             "', which does not exist or is not readable.");
      const std::filesystem::path directory =
        std::filesystem::absolute(path).parent_path();
      std::string  line;
      unsigned int number = 0;
      while (std::getline(in, line))
        {
          ++number;
          const auto first = line.find_first_not_of(" \t");
          if (first != std::string::npos &&
              line.compare(first, 8, "include ") == 0)
            {
              std::string target = line.substr(first + 8);
              target.erase(0, target.find_first_not_of(" \t"));
              target.erase(target.find_last_not_of(" \t\r") + 1);
              std::filesystem::path included(target);
              if (included.is_relative())
                included = directory / included;
              inline_file(included.lexically_normal(),
                          path.string(),
                          depth + 1,
                          text,
                          origin);
            }
          else
            {
              text += line + '\n';
              origin.emplace_back(path.string(), number);
            }
        }
    }
  } // namespace

  ParameterFile::ParameterFile(const std::string &path)
      : file_path(path)
  {
    inline_file(path, "", 0, text, line_origin);
  }

  void
  ParameterFile::parse(dealii::ParameterHandler &prm,
                       const bool                skip_undefined) const
  {
    std::istringstream in(text);
    try
      {
        prm.parse_input(in, file_path, "", skip_undefined);
      }
    catch (const dealii::ExceptionBase &error)
      {
        // Point at the file and line the user wrote, not at the inlined text.
        std::string      message = user_message(error);
        const std::regex location("Line <([0-9]+)> of file <[^>:]*>?");
        std::smatch      match;
        if (std::regex_search(message, match, location))
          {
            const unsigned int line = std::stoul(match[1].str());
            if (line >= 1 && line <= line_origin.size())
              message.replace(match.position(0),
                              match.length(0),
                              "line " +
                                std::to_string(line_origin[line - 1].second) +
                                " of '" + line_origin[line - 1].first + "'");
          }
        throw InputError("In parameter file '" + file_path + "': " + message);
      }
  }

  const std::string &
  ParameterFile::path() const
  {
    return file_path;
  }

  void
  rethrow_as_input_error(const std::string &context)
  {
    try
      {
        throw;
      }
    catch (const dealii::ExceptionBase &error)
      {
        // deal.II names entries in its mangled form, e.g.
        // "Materials.Interface_20type_208.Cohesion_20_28MPa_29": spell them as
        // the user writes them, "Materials/Interface type 8/Cohesion (MPa)".
        const std::string message = user_message(error);
        const std::regex  mangled("[A-Za-z0-9_.]*_[0-9a-f]{2}[A-Za-z0-9_.]*");
        std::string       result;
        auto              last = message.cbegin();
        for (std::sregex_iterator it(message.begin(), message.end(), mangled),
             end;
             it != end;
             ++it)
          {
            result.append(last, message.cbegin() + it->position());
            const std::string word = it->str();
            for (std::size_t i = 0; i < word.size(); ++i)
              if (const int code =
                    (word[i] == '_' && i + 2 < word.size() &&
                     std::isxdigit(word[i + 1]) && std::isxdigit(word[i + 2])) ?
                      std::stoi(word.substr(i + 1, 2), nullptr, 16) :
                      0;
                  code >= 0x20 && code < 0x7f && !std::isalnum(code))
                {
                  // deal.II mangles exactly the characters that are not
                  // letters or digits.
                  result += static_cast<char>(code);
                  i += 2;
                }
              else
                result += word[i] == '.' ? '/' : word[i];
            last = message.cbegin() + it->position() + it->length();
          }
        result.append(last, message.cend());
        throw InputError(context + ": " + result);
      }
  }
} // namespace grainczm
