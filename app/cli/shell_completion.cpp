// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli/shell_completion.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace posturelab::cli {
namespace {

/// What the value of an option is completed with.
enum class ValueKind { None, File, Folder };

struct OptionModel {
  std::vector<std::string> names;  ///< "-h", "--help"
  int values = 0;                  ///< 0: a flag
  ValueKind kind = ValueKind::None;
  std::vector<std::string> valueNames;  ///< "A1", "A2", "ALPHA0" (one per value)
  std::string help;
};

struct CommandModel {
  std::string name;  ///< empty: the program itself
  std::string help;
  std::vector<OptionModel> options;
  bool takesFiles = false;  ///< has positionals (SCENE, DIR): complete file names
};

ValueKind kindOf(const std::string& valueText) {
  if (valueText.find("DIR") != std::string::npos) return ValueKind::Folder;
  for (const char* hint : {"FILE", "SCENE", ".png", ".csv", ".json", "OUT"})
    if (valueText.find(hint) != std::string::npos) return ValueKind::File;
  return ValueKind::None;
}

/// The first sentence of `text`, at most about 70 characters, on one line.
std::string shortHelp(const std::string& text) {
  std::string line = text.substr(0, text.find_first_of(";\n"));
  if (line.size() > 70) {
    const auto cut = line.rfind(' ', 67);
    line = line.substr(0, cut == std::string::npos ? 67 : cut) + "…";
  }
  return line;
}

CommandModel modelOf(const CLI::App& app, const std::string& name) {
  CommandModel command{name, shortHelp(app.get_description()), {}, false};
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_group().empty()) continue;  // hidden
    if (option->get_positional()) {
      command.takesFiles = true;
      continue;
    }
    OptionModel model;
    for (const std::string& s : option->get_snames()) model.names.push_back("-" + s);
    for (const std::string& l : option->get_lnames()) model.names.push_back("--" + l);
    // A flag (CLI11: expected(0)) takes no value; an option at least one.
    const bool flag = option->get_expected_max() == 0 || option->get_type_size_max() == 0;
    model.values = flag ? 0 : std::max(1, option->get_expected_min());
    const std::string valueText =
        option->get_option_text().empty() ? option->get_type_name() : option->get_option_text();
    model.kind = model.values == 0 ? ValueKind::None : kindOf(valueText);
    std::istringstream words(valueText);
    for (std::string word; words >> word;) model.valueNames.push_back(word);
    model.valueNames.resize(static_cast<std::size_t>(model.values), model.valueNames.empty() ? "VALUE" : model.valueNames.back());
    model.help = shortHelp(option->get_description());
    command.options.push_back(std::move(model));
  }
  return command;
}

std::string functionName(const std::string& program) {
  std::string name = "_" + program;
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

std::string bashScript(const CommandModel& top, const std::vector<CommandModel>& commands,
                       const std::string& program) {
  std::vector<std::string> names;
  for (const CommandModel& command : commands) names.push_back(command.name);
  std::ostringstream s;
  const std::string function = functionName(program);
  s << "# bash completion for " << program << ", written by `" << program << " --completion bash`.\n"
    << function << "() {\n"
    << "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
    << "  local command='' i options files folders values positional\n";
  if (!commands.empty()) {
    s << "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
      << "    case ${COMP_WORDS[i]} in\n"
      << "      " << [&] {
           std::string alternatives;
           for (const std::string& name : names) alternatives += (alternatives.empty() ? "" : "|") + name;
           return alternatives;
         }() << ") command=${COMP_WORDS[i]}; break ;;\n"
      << "    esac\n"
      << "  done\n";
  }
  s << "  case $command in\n";
  auto emit = [&](const CommandModel& command, const std::string& label) {
    std::vector<std::string> options, files, folders, values;
    for (const OptionModel& option : command.options) {
      for (const std::string& name : option.names) {
        options.push_back(name);
        if (option.values == 0) continue;
        (option.kind == ValueKind::File     ? files
         : option.kind == ValueKind::Folder ? folders
                                            : values)
            .push_back(name);
      }
    }
    s << "    " << label << ") options='" << joined(options) << "' files='" << joined(files)
      << "' folders='" << joined(folders) << "' values='" << joined(values)
      << "' positional=" << (command.takesFiles ? 1 : 0) << " ;;\n";
  };
  emit(top, "''");
  for (const CommandModel& command : commands) emit(command, command.name);
  s << "  esac\n"
    << "  case \" $files \" in *\" $prev \"*) mapfile -t COMPREPLY < <(compgen -f -- \"$cur\"); return ;; esac\n"
    << "  case \" $folders \" in *\" $prev \"*) mapfile -t COMPREPLY < <(compgen -d -- \"$cur\"); return ;; esac\n"
    << "  case \" $values \" in *\" $prev \"*) COMPREPLY=(); return ;; esac\n"
    << "  if [[ $cur == -* ]]; then\n"
    << "    mapfile -t COMPREPLY < <(compgen -W \"$options\" -- \"$cur\")\n"
    << "  elif [[ -z $command && -n '" << joined(names) << "' ]]; then\n"
    << "    mapfile -t COMPREPLY < <(compgen -W '" << joined(names) << "' -- \"$cur\")\n"
    << "  elif ((positional)); then\n"
    << "    mapfile -t COMPREPLY < <(compgen -f -- \"$cur\")\n"
    << "  else\n"
    << "    COMPREPLY=()\n"
    << "  fi\n"
    << "}\n"
    << "complete -o filenames -F " << function << " " << program << "\n";
  return s.str();
}

/// `text` inside a zsh single-quoted _arguments spec: no quote, no brackets.
std::string zshText(std::string text) {
  std::string clean;
  for (const char c : text) {
    if (c == '\'') clean += "'\\''";
    else if (c == '[') clean += '(';
    else if (c == ']') clean += ')';
    else if (c == ':') clean += "\\:";
    else clean += c;
  }
  return clean;
}

void zshArguments(std::ostringstream& s, const CommandModel& command, const std::string& indent,
                  bool withCommands) {
  s << indent << "_arguments -C";
  for (const OptionModel& option : command.options) {
    std::string exclusion = "(";
    for (const std::string& name : option.names) exclusion += (exclusion.size() > 1 ? " " : "") + name;
    exclusion += ")";
    for (const std::string& name : option.names) {
      s << " \\\n" << indent << "  '" << (option.names.size() > 1 ? exclusion : "") << name << "["
        << zshText(option.help) << "]";
      for (const std::string& value : option.valueNames) {
        s << ":" << zshText(value) << ":";
        s << (option.kind == ValueKind::File ? "_files" : option.kind == ValueKind::Folder ? "_files -/" : " ");
      }
      s << "'";
    }
  }
  if (withCommands)
    s << " \\\n" << indent << "  '1:command:->command' \\\n" << indent << "  '*::argument:->argument'";
  else if (command.takesFiles)
    s << " \\\n" << indent << "  '*:file:_files'";
  s << "\n";
}

std::string zshScript(const CommandModel& top, const std::vector<CommandModel>& commands,
                      const std::string& program) {
  std::ostringstream s;
  const std::string function = functionName(program);
  s << "#compdef " << program << "\n"
    << "# zsh completion for " << program << ", written by `" << program << " --completion zsh`.\n"
    << function << "() {\n";
  if (commands.empty()) {
    zshArguments(s, top, "  ", false);
  } else {
    s << "  local curcontext=$curcontext state line\n"
      << "  local -a commands\n"
      << "  commands=(\n";
    for (const CommandModel& command : commands)
      s << "    '" << zshText(command.name) << ":" << zshText(command.help) << "'\n";
    s << "  )\n";
    zshArguments(s, top, "  ", true);
    s << "  case $state in\n"
      << "    command) _describe -t commands '" << program << " command' commands ;;\n"
      << "    argument)\n"
      << "      case ${words[1]} in\n";
    for (const CommandModel& command : commands) {
      s << "        " << command.name << ")\n";
      zshArguments(s, command, "          ", false);
      s << "          ;;\n";
    }
    s << "      esac ;;\n"
      << "  esac\n";
  }
  s << "}\n"
    << function << " \"$@\"\n";
  return s.str();
}

}  // namespace

std::optional<Shell> shellFromName(const std::string& name) {
  if (name == "bash") return Shell::Bash;
  if (name == "zsh") return Shell::Zsh;
  return std::nullopt;
}

std::string completionScript(const CLI::App& app, const std::string& program, Shell shell) {
  const CommandModel top = modelOf(app, "");
  std::vector<CommandModel> commands;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    commands.push_back(modelOf(*sub, sub->get_name()));
  return shell == Shell::Bash ? bashScript(top, commands, program) : zshScript(top, commands, program);
}

}  // namespace posturelab::cli
