#!/usr/bin/env python3
"""Tables for the results pages, made from the CSV files the commands write.

Only what the commands measured goes in: this script picks columns, lines up rows from
several files and formats them; it computes nothing but a count. Standard library only.

  results_tables.py columns --cols SPEC [--cases 1,8] LABEL=FILE.csv ...
      one row per (file, case): LABEL, case, then each column of SPEC;
  results_tables.py side-by-side --cols SPEC A.csv B.csv
      one row per case of A: each cell "a / b", B's row of the same case;
  results_tables.py outcomes LABEL=compare.csv ...
      one row per scenario, one column per file: how the run ended (compare.csv);
  results_tables.py demote FILE.md
      the Markdown file with each heading one level down (a command's page inside ours);
  results_tables.py agmon TEAM.json
      an agmon team's sizes, and its PPD_i measured beside the model's (team.json's metrics).

SPEC is comma-separated HEADER=COLUMN[:DIGITS][+std]: the column's value with DIGITS
decimals (default 3), and with "+std" its COLUMN_std as "mean ± std".
"""

import csv
import json
import sys


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def parse_spec(spec):
    columns = []
    for item in spec.split(","):
        header, _, rest = item.rpartition("=")
        with_std = rest.endswith("+std")
        rest = rest[:-4] if with_std else rest
        name, _, digits = rest.partition(":")
        columns.append((header, name, int(digits) if digits else 3, with_std))
    return columns


def cell(row, name, digits, with_std):
    if row is None:
        return ""
    text = row.get(name, "")
    if text == "":
        return ""
    try:
        value = f"{float(text):.{digits}f}"
    except ValueError:
        return text
    std = row.get(name + "_std", "") if with_std else ""
    return f"{value} ± {float(std):.{digits}f}" if std else value


def markdown(headers, rows):
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def labelled(args):
    for arg in args:
        label, _, path = arg.partition("=")
        yield label, path


def option(args, name, default=None):
    if name in args:
        i = args.index(name)
        value = args[i + 1]
        del args[i:i + 2]
        return value
    return default


def columns_command(args):
    spec = parse_spec(option(args, "--cols"))
    cases = option(args, "--cases")
    wanted = set(cases.split(",")) if cases else None
    rows = []
    for label, path in labelled(args):
        for row in read_rows(path):
            if wanted is None or row["case"] in wanted:
                rows.append([label, row["case"]] + [cell(row, n, d, s) for _, n, d, s in spec])
    print(markdown(["", "case"] + [h for h, _, _, _ in spec], rows))


def side_by_side_command(args):
    spec = parse_spec(option(args, "--cols"))
    a_rows, b_rows = read_rows(args[0]), read_rows(args[1])
    b_by_case = {row["case"]: row for row in b_rows}
    rows = []
    for a in a_rows:
        b = b_by_case.get(a["case"])
        rows.append([a["case"]] + [f"{cell(a, n, d, s)} / {cell(b, n, d, s)}".strip(" /")
                                   if cell(a, n, d, s) or cell(b, n, d, s) else ""
                                   for _, n, d, s in spec])
    print(markdown(["case"] + [h for h, _, _, _ in spec], rows))


def outcomes_command(args):
    files = list(labelled(args))
    table = {}
    for label, path in files:
        for row in read_rows(path):
            status = row["status"] if row["collisions"] in ("", "0") else row["status"] + ", collided"
            table.setdefault(row["scenario"], {})[label] = status
    rows = [[scenario] + [by_label.get(label, "") for label, _ in files] for scenario, by_label in table.items()]
    print(markdown(["scenario"] + [label for label, _ in files], rows))


def demote_command(args):
    with open(args[0]) as f:
        for line in f:
            print("#" + line if line.startswith("#") else line, end="")
    print()


def agmon_command(args):
    with open(args[0]) as f:
        team = json.load(f)
    plan, measured = team["agmon"], team["metrics"]["agmon"]
    print(f"{team['size']} robots, status {team['status']}, {team['collisions']} collisions; d = {plan['segments']} "
          f"segments of {plan['segment_m']:.3f} m, a step of {plan['step_s']:.3f} s, t = {plan['intruder_steps']} "
          f"steps, tau = {plan['turn_steps']}, p = {plan['p']:.4f}, {plan['turns']} turn-backs in "
          f"{plan['decisions']} decisions; {measured['samples']} (moment, robot) pairs.\n")
    rows = [[str(i + 1), f"{m:.3f}", f"{a:.3f}"]
            for i, (m, a) in enumerate(zip(measured["ppd_measured"], measured["ppd_model"]))]
    rows.append([f"weakest (measured at i = {measured['weakest_segment']})", f"{measured['weakest_measured']:.3f}",
                 f"{measured['min_model']:.3f}"])
    print(markdown(["segment i", "PPD_i measured", "PPD_i, the model"], rows))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    command, args = sys.argv[1], sys.argv[2:]
    commands = {"columns": columns_command, "side-by-side": side_by_side_command,
                "outcomes": outcomes_command, "demote": demote_command, "agmon": agmon_command}
    if command not in commands:
        sys.exit(f"results_tables.py: unknown command '{command}'\n{__doc__}")
    commands[command](args)


if __name__ == "__main__":
    main()
