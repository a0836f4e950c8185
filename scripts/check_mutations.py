"""Every mutation of Testing/mutations.txt still applies: its exact text is in its file.

A refactor that moves or rewrites the code a mutation names makes the mutation stale, and
scripts/mutate.sh would then skip it silently; this check (a ctest entry) names such lines.

    python3 scripts/check_mutations.py [ROOT]
"""
import os
import sys


def stale_mutations(root):
    stale = []
    with open(os.path.join(root, "Testing", "mutations.txt")) as lines:
        for number, line in enumerate(lines, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            parts = line.split(" ||| ")
            if len(parts) != 3:
                stale.append((number, "not 'file ||| text ||| replacement'"))
                continue
            path, text, _ = parts
            try:
                with open(os.path.join(root, path)) as source:
                    found = text.replace("\\n", "\n") in source.read()
            except OSError as error:
                stale.append((number, f"{path}: {error.strerror}"))
                continue
            if not found:
                stale.append((number, f"{path} no longer holds: {text[:80]}"))
    return stale


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    stale = stale_mutations(root)
    for number, why in stale:
        print(f"Testing/mutations.txt:{number}: stale: {why}")
    print(f"{len(stale)} stale mutations" if stale else "every mutation applies")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
