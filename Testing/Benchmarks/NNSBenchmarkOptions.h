// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSBenchmarkOptions.h
 * @brief The benchmark programs' named command-line options and their --help.
 *
 * Each program declares its options with a default, a metavariable and a line of help; Parse()
 * reads `--name VALUE`, `--name=VALUE` and flags, and prints the help for --help. Options that
 * may repeat (--mesh) collect every value. There are no positional arguments, so a command line
 * says what each number is.
 */
#ifndef NNSBenchmarkOptions_h
#define NNSBenchmarkOptions_h

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace nnsbenchmark
{
class Options
{
public:
  Options(const char* program, const char* summary)
    : Program(program)
    , Summary(summary)
  {
  }

  void Flag(const char* name, bool* value, const char* help)
  {
    this->Add(name, "", help, "",
      [value](const std::string&)
      {
        *value = true;
        return true;
      });
  }

  void Int(const char* name, int* value, const char* metavar, const char* help)
  {
    this->Add(name, metavar, help, std::to_string(*value),
      [value](const std::string& text)
      {
        char* end = nullptr;
        const long parsed = std::strtol(text.c_str(), &end, 10);
        *value = static_cast<int>(parsed);
        return !text.empty() && *end == '\0';
      });
  }

  void Double(const char* name, double* value, const char* metavar, const char* help)
  {
    char shown[32];
    // Whole numbers in full (1000000, not 1e+06): they are cell counts.
    std::snprintf(
      shown, sizeof(shown), *value == static_cast<long long>(*value) ? "%.0f" : "%g", *value);
    this->Add(name, metavar, help, shown,
      [value](const std::string& text)
      {
        char* end = nullptr;
        *value = std::strtod(text.c_str(), &end);
        return !text.empty() && *end == '\0';
      });
  }

  void String(const char* name, std::string* value, const char* metavar, const char* help)
  {
    this->Add(name, metavar, help, *value,
      [value](const std::string& text)
      {
        *value = text;
        return true;
      });
  }

  /// An option that may be given several times; each value is appended.
  void Strings(
    const char* name, std::vector<std::string>* values, const char* metavar, const char* help)
  {
    this->Add(name, metavar, help, "",
      [values](const std::string& text)
      {
        values->push_back(text);
        return true;
      });
  }

  /**
   * Reads the command line. Returns true when the program goes on; otherwise `status` is the
   * exit status: 0 after --help, 2 after a wrong command line (the message and the usage go to
   * stderr).
   */
  bool Parse(int argc, char* argv[], int& status)
  {
    for (int i = 1; i < argc; ++i)
    {
      std::string word = argv[i];
      if (word == "--help" || word == "-h")
      {
        this->PrintHelp(stdout);
        status = 0;
        return false;
      }
      std::string value;
      const size_t equals = word.find('=');
      const bool inlineValue = word.compare(0, 2, "--") == 0 && equals != std::string::npos;
      if (inlineValue)
      {
        value = word.substr(equals + 1);
        word = word.substr(0, equals);
      }
      const Option* option = this->Find(word);
      if (!option)
      {
        return this->Fail(status, "unknown option " + word);
      }
      if (option->Metavar.empty() && inlineValue)
      {
        return this->Fail(status, word + " takes no value");
      }
      if (!option->Metavar.empty() && !inlineValue)
      {
        if (i + 1 >= argc)
        {
          return this->Fail(status, word + " needs a value (" + option->Metavar + ")");
        }
        value = argv[++i];
      }
      if (!option->Read(value))
      {
        return this->Fail(status, "bad value for " + word + ": " + value);
      }
    }
    return true;
  }

private:
  struct Option
  {
    std::string Name;
    std::string Metavar; // empty for a flag
    std::string Help;
    std::string Default;
    std::function<bool(const std::string&)> Read;
  };

  void Add(const char* name, const char* metavar, const char* help, const std::string& shown,
    std::function<bool(const std::string&)> read)
  {
    this->List.push_back(Option{ name, metavar, help, shown, std::move(read) });
  }

  const Option* Find(const std::string& name) const
  {
    for (const Option& option : this->List)
    {
      if (option.Name == name)
      {
        return &option;
      }
    }
    return nullptr;
  }

  bool Fail(int& status, const std::string& message) const
  {
    std::fprintf(stderr, "%s: %s\n\n", this->Program.c_str(), message.c_str());
    this->PrintHelp(stderr);
    status = 2;
    return false;
  }

  void PrintHelp(FILE* out) const
  {
    std::fprintf(
      out, "usage: %s [options]\n\n%s\n\noptions:\n", this->Program.c_str(), this->Summary.c_str());
    PrintEntry(out, "--help", "print this help and exit");
    for (const Option& option : this->List)
    {
      std::string help = option.Help;
      if (!option.Default.empty())
      {
        help += " (default " + option.Default + ")";
      }
      PrintEntry(
        out, option.Metavar.empty() ? option.Name : option.Name + " " + option.Metavar, help);
    }
  }

  // One option's line: its name, then its help wrapped at 79 columns under a 26-column margin.
  static void PrintEntry(FILE* out, const std::string& left, const std::string& help)
  {
    const size_t margin = 26, width = 79;
    std::string line = "  " + left;
    line += left.size() + 3 <= margin ? std::string(margin - line.size(), ' ')
                                      : "\n" + std::string(margin, ' ');
    size_t column = line.size() - line.rfind('\n') - 1;
    for (size_t start = 0; start < help.size();)
    {
      size_t end = help.find(' ', start);
      end = end == std::string::npos ? help.size() : end;
      const std::string word = help.substr(start, end - start);
      if (column > margin && column + 1 + word.size() > width)
      {
        line += "\n" + std::string(margin, ' ');
        column = margin;
      }
      else if (column > margin)
      {
        line += ' ';
        ++column;
      }
      line += word;
      column += word.size();
      start = end + 1;
    }
    std::fprintf(out, "%s\n", line.c_str());
  }

  std::string Program;
  std::string Summary;
  std::vector<Option> List;
};
}

#endif
