// SPDX-License-Identifier: GPL-3.0-or-later
// posturelab-cli's command line (CLI11), in process: values that look like options, --opt=value,
// strict numbers, one-line refusals with exit 2, --version, --help within 80 columns with
// defaults and accepted values, "-" for standard input, and the shell completion scripts.
#include <QtTest>

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <fstream>
#include <sstream>

#include "app/cli/cli.hpp"
#include "app/cli/command.hpp"
#include "app/cli/help_formatter.hpp"

namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome cli(const std::vector<std::string>& args, const std::string& input = {}) {
  std::istringstream in(input);
  std::ostringstream out, err;
  const int code = posturelab::cli::runCli(args, in, out, err);
  return {code, out.str(), err.str()};
}

std::string paperScene() { return POSTURELAB_SCENES_DIR "/paper.json"; }

std::string fileText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

long long lineCount(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

/// A refusal: exit 2, nothing on stdout, one line on stderr that names `mention`.
#define QVERIFY_REFUSED(outcome, mention)                                                   \
  do {                                                                                     \
    QCOMPARE((outcome).code, 2);                                                           \
    QVERIFY((outcome).out.empty());                                                        \
    QVERIFY2(lineCount((outcome).err) == 1, (outcome).err.c_str());                        \
    QVERIFY2((outcome).err.find(mention) != std::string::npos, (outcome).err.c_str());     \
  } while (false)

}  // namespace

class TestCliArguments : public QObject {
  Q_OBJECT
 private slots:
  void negativeNumbersAreValues() {
    const Outcome fk = cli({"fk", "--links", "3", "--link-length", "0.5", "--posture", "1", "-2", "3e-1"});
    QVERIFY2(fk.code == 0, fk.err.c_str());
    const Outcome ik = cli({"ik", "--links", "7", "--link-length", "0.5", "--x", "2", "--y", "-1",
                            "--alpha0", "-.3", "--branch", "-"});
    QVERIFY2(ik.code == 0, ik.err.c_str());
    QVERIFY(ik.out.find("\"alpha0\":-0.3") != std::string::npos);
  }

  void equalsFormIsTheSame() {
    const Outcome spaced = cli({"ik", "--links", "7", "--link-length", "0.5", "--x", "2", "--y", "-1",
                                "--alpha0", "0.3", "--branch", "-"});
    const Outcome joined = cli({"ik", "--links=7", "--link-length=0.5", "--x=2", "--y=-1",
                                "--alpha0=0.3", "--branch=-"});
    QCOMPARE(spaced.code, 0);
    QCOMPARE(joined.code, 0);
    QCOMPARE(joined.out, spaced.out);
  }

  void refusesUnknownRepeatedAndShort() {
    const std::vector<std::string> fk = {"fk", "--links", "3", "--link-length", "1"};
    auto with = [&](std::vector<std::string> extra) {
      std::vector<std::string> args = fk;
      args.insert(args.end(), extra.begin(), extra.end());
      return cli(args);
    };
    QVERIFY_REFUSED(with({"--posture", "0", "0", "0", "--nope", "1"}), "--nope");
    QVERIFY_REFUSED(with({"--posture", "0", "0", "0", "--links", "4"}), "--links");
    QVERIFY_REFUSED(with({"--posture", "1", "2"}), "--posture");
    QVERIFY_REFUSED(with({"--posture", "0", "0", "0", "stray"}), "stray");
    QVERIFY_REFUSED(with({}), "--posture");
  }

  void numbersAreStrict() {
    for (const char* bad : {"1.5x", "nan", "inf", "", "0x"}) {
      const Outcome run = cli({"ik", "--links", "3", "--link-length", "1", "--x", bad, "--y", "0", "--alpha0", "0"});
      QVERIFY_REFUSED(run, "--x");
    }
    QVERIFY_REFUSED(cli({"fk", "--links", "0", "--link-length", "1", "--posture", "0", "0", "0"}),
                    "--links: must be between 1 and 100000, got 0");
    QVERIFY_REFUSED(cli({"fk", "--links", "2.5", "--link-length", "1", "--posture", "0", "0", "0"}),
                    "--links: expected an integer");
    QVERIFY_REFUSED(cli({"fk", "--links", "2", "--link-length", "-1", "--posture", "0", "0", "0"}),
                    "--link-length: must be between 1e-06 and 10000 m");
  }

  void namesAreChecked() {
    QVERIFY_REFUSED(cli({"run", paperScene(), "--controller", "magic"}),
                    "unknown controller 'magic' (feedforward, pd, open-loop, computed-torque, all)");
    QVERIFY_REFUSED(cli({"run", paperScene(), "--plant", "water"}), "unknown plant 'water' (rigid, box2d)");
    QVERIFY_REFUSED(cli({"ik", "--links", "3", "--link-length", "1", "--x", "1", "--y", "0", "--alpha0", "0",
                         "--branch", "up"}),
                    "--branch");
  }

  void helpListsEveryCommandAndUnknownFails() {
    const Outcome help = cli({"--help"});
    QCOMPARE(help.code, 0);
    QVERIFY(help.err.empty());
    for (const auto& command : posturelab::cli::commands())
      QVERIFY2(help.out.find("\n  " + std::string(command.name) + " ") != std::string::npos,
               std::string(command.name).c_str());
    QVERIFY(help.out.find("Exit status: 0 ok") != std::string::npos);
    QCOMPARE(cli({"help"}).out, help.out);
    QVERIFY_REFUSED(cli({"frobnicate"}), "frobnicate");
    QVERIFY_REFUSED(cli({"help", "frobnicate"}), "frobnicate");
    const Outcome none = cli({});
    QCOMPARE(none.code, 2);
    QVERIFY(none.out.empty());
    QVERIFY(none.err.find("run") != std::string::npos);  // the help, on stderr
  }

  void commandHelpShowsDefaultsAndAcceptedValues() {
    const Outcome plan = cli({"plan", "--help"});
    QCOMPARE(plan.code, 0);
    QVERIFY2(plan.out.find("Usage: posturelab-cli plan [OPTIONS] SCENE") != std::string::npos, plan.out.c_str());
    for (const char* text : {"--goal-tip X Y", "--goal-posture A1 A2 ALPHA0", "(default: 1)", "(default: 5)",
                             "(default: rrt-connect)", "rrt-star", "(default: 0.005)"})
      QVERIFY2(plan.out.find(text) != std::string::npos, text);
    const Outcome run = cli({"help", "run"});
    QCOMPARE(run.code, 0);
    for (const char* text : {"computed-torque", "rigid", "box2d", "(default: 1000x600)", "(default: 96)",
                             "(default: all)", "--plot-log"})
      QVERIFY2(run.out.find(text) != std::string::npos, text);
    // --help anywhere after the command, even beside arguments that are not valid yet.
    QCOMPARE(cli({"ik", "--x", "1", "--help"}).out, cli({"ik", "--help"}).out);
  }

  void helpFitsEightyColumns() {
    std::vector<std::string> texts = {posturelab::cli::cliHelp()};
    for (const auto& command : posturelab::cli::commands())
      texts.push_back(posturelab::cli::cliHelp(std::string(command.name)));
    for (const std::string& text : texts) {
      QVERIFY(!text.empty());
      std::istringstream lines(text);
      std::string line;
      while (std::getline(lines, line))
        QVERIFY2(posturelab::cli::displayWidth(line) <= 80, line.c_str());
    }
  }

  void wrapKeepsWordsAndIndent() {
    using posturelab::cli::wrapText;
    QCOMPARE(wrapText("aa bb cc", 5), std::string("aa bb\ncc"));
    QCOMPARE(wrapText("aa bb cc", 8, 3), std::string("aa bb\n   cc"));
    QCOMPARE(wrapText("λλλ α", 5), std::string("λλλ α"));  // code points, not bytes
    QCOMPARE(wrapText("one\ntwo", 80), std::string("one\ntwo"));
    QCOMPARE(wrapText("averyveryverylongword x", 5), std::string("averyveryverylongword\nx"));
  }

  void versionIsOneLine() {
    const Outcome version = cli({"--version"});
    QCOMPARE(version.code, 0);
    QVERIFY(version.err.empty());
    QVERIFY2(version.out.rfind("posturelab-cli ", 0) == 0 && lineCount(version.out) == 1, version.out.c_str());
    QVERIFY(version.out.find_first_of("0123456789") != std::string::npos);
  }

  void completionScriptsKnowEveryCommand() {
    const Outcome bash = cli({"--completion", "bash"});
    QCOMPARE(bash.code, 0);
    QVERIFY(bash.out.find("complete -o filenames -F _posturelab_cli posturelab-cli") != std::string::npos);
    const Outcome zsh = cli({"--completion", "zsh"});
    QCOMPARE(zsh.code, 0);
    QVERIFY(zsh.out.rfind("#compdef posturelab-cli\n", 0) == 0);
    for (const auto& command : posturelab::cli::commands()) {
      const std::string name(command.name);
      QVERIFY2(bash.out.find("|" + name) != std::string::npos || bash.out.find(name + "|") != std::string::npos,
               name.c_str());
      QVERIFY2(zsh.out.find("    '" + name + ":") != std::string::npos, name.c_str());
    }
    QVERIFY(bash.out.find("--controller") != std::string::npos);  // a command's options
    QVERIFY(bash.out.find("folders='--out'") != std::string::npos);  // run --out DIR: folders
    QVERIFY_REFUSED(cli({"--completion", "fish"}), "fish");
    // Flags take no value: zsh asks for none after them (bash: bashCompletesAfterAFlag).
    const auto zshLine = [&](const std::string& option) {
      auto at = zsh.out.find("'" + option + "[");                 // '--json[…]
      if (at == std::string::npos) at = zsh.out.find(")" + option + "[");  // '(-h --help)--help[…]
      return at == std::string::npos ? std::string() : zsh.out.substr(at, zsh.out.find('\n', at) - at);
    };
    for (const char* flag : {"--json", "--quiet", "--help", "--version"}) {
      const std::string line = zshLine(flag);
      QVERIFY2(!line.empty() && line.find(":VALUE:") == std::string::npos, (flag + (": " + line)).c_str());
    }
    QVERIFY2(zshLine("--controller").find(":NAME|all:") != std::string::npos, zshLine("--controller").c_str());
  }

  // bash completes an option after a flag (the word after --json is not its value).
  void bashCompletesAfterAFlag() {
    if (QStandardPaths::findExecutable("bash").isEmpty()) QSKIP("no bash");
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString script = dir.filePath("posturelab-cli.bash");
    {
      std::ofstream file(script.toStdString());
      file << cli({"--completion", "bash"}).out;
    }
    const auto offers = [&](const QStringList& words) {
      QProcess bash;
      bash.start("bash", QStringList{"-c",
                                     R"sh(source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1));
                                        _posturelab_cli; printf '%s\n' "${COMPREPLY[@]}")sh",
                                     "_", script} + words);
      bash.waitForFinished(-1);
      return QString::fromUtf8(bash.readAllStandardOutput()).split('\n', Qt::SkipEmptyParts);
    };
    QCOMPARE(offers({"posturelab-cli", "run", "scene.json", "--json", "--qu"}), QStringList{"--quiet"});
    QCOMPARE(offers({"posturelab-cli", "run", "scene.json", "--quiet", "--js"}), QStringList{"--json"});
    // After an option that takes a value, no option is offered.
    QVERIFY(!offers({"posturelab-cli", "run", "scene.json", "--every", "--qu"}).contains("--quiet"));
  }

  void standardInputIsDash() {
    const std::string text = fileText(paperScene());
    QVERIFY(!text.empty());
    const Outcome fromFile = cli({"validate", paperScene()});
    const Outcome fromInput = cli({"validate", "-"}, text);
    QCOMPARE(fromInput.code, 0);
    QCOMPARE(fromInput.out, "-" + fromFile.out.substr(paperScene().size()));
    QVERIFY_REFUSED(cli({"validate", "-"}, "{ \"format\": "), "standard input: malformed JSON at line 1");
    const Outcome run = cli({"run", "-", "--controller", "pd"}, text);
    QCOMPARE(run.code, 0);
    QVERIFY(run.out.find("\npd ") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestCliArguments)
#include "test_cli_arguments.moc"
