"""What the command line says, and when: every option checked before any work (a bad value, a point outside the
source, no X display for a picture: exit 2, one line, nothing written, no stage timed), warnings where the result is
not what was asked, one line per usage error, each file named once, results on stdout and 'wrote' lines on stderr
(silenced by --quiet)."""
import os
import subprocess

LPS = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "cli_messages")
os.makedirs(temp, exist_ok=True)
bunny = os.path.join(data, "bunny_npm.off")


def lps(*args, env=None):
    return subprocess.run([LPS, *args], capture_output=True, text=True, env=env)


def usage_error(*args, env=None, says=()):
    """A usage error: exit 2, exactly one line on stderr (an "lps: error:" one), nothing on stdout."""
    result = lps(*args, env=env)
    lines = result.stderr.strip().split("\n")
    assert result.returncode == 2, (args, result.returncode, result.stderr)
    assert len(lines) == 1 and lines[0].startswith("lps: error: "), (args, result.stderr)
    assert "timing" not in result.stderr and result.stdout == "", (args, result.stdout)
    for text in says:
        assert text in lines[0], (args, text, lines[0])
    return lines[0]


out = os.path.join(temp, "never.vtp")
no_display = {k: v for k, v in os.environ.items() if k != "DISPLAY"}

# Checked before the work: a bad value of an option the signature or the context would read late.
usage_error("context", bunny, "-o", out, "--rings", "foo", "--timing", says=("--rings",))
usage_error("context", bunny, "-o", out, "--paper", "--levels", "0", says=("--levels",))
usage_error("match", bunny, "--point", "100", "-o", out, "-k", "x", says=("-k",))
usage_error("match", bunny, "--point", "100", "-o", out, "--merge-factor", "-1", says=("--merge-factor",))
usage_error("match", bunny, "--point", "100", "-o", out, "--exclude-radius", "foo", says=("--exclude-radius",))
usage_error("match", bunny, "--point", "99999", "-o", out, says=("--point", "0..1838", "99999"))
usage_error("segment", bunny, "-n", "0", "-o", out, says=("-n",))
usage_error("segment", bunny, "-n", "3", "--boundary-reach", "2", "-o", out, says=("--boundary-reach",))
usage_error("hks", bunny, "--eigenpairs", "1", "-o", out, says=("--eigenpairs",))
# No display: refused before the signature is computed or written.
usage_error("signature", bunny, "-o", out, "--png", os.path.join(temp, "never.png"), env=no_display,
            says=("X display", "xvfb-run"))
usage_error("segment", bunny, "-n", "2", "-o", out, "--png", os.path.join(temp, "never.png"), env=no_display)
usage_error("bestview", bunny, "-o", os.path.join(temp, "never.png"), env=no_display)
batch_in = os.path.join(temp, "batch_in")
os.makedirs(batch_in, exist_ok=True)
with open(bunny) as source, open(os.path.join(batch_in, "bunny.off"), "w") as copy:
    copy.write(source.read())
usage_error("batch", batch_in, "-o", os.path.join(temp, "batch_never"), "--steps", "signature,bestview",
            env=no_display, says=("bestview step",))
assert not os.path.exists(out) and not os.path.exists(os.path.join(temp, "batch_never"))

# One line that helps: an unknown command suggests the commands it is close to, not "lps sig --help".
line = usage_error("sig", says=("did you mean 'signature'",))
assert "lps sig --help" not in line, line
usage_error("signature", bunny, "-o", out, "--robustt", says=("unknown option --robustt", "lps signature --help"))

# A file named once in its error.
empty = os.path.join(temp, "empty.off")
open(empty, "w").close()
result = lps("signature", empty, "-o", out)
assert result.returncode == 1 and result.stderr.count(empty) == 1, result.stderr

# Fewer candidates than asked: a warning says why.
result = lps("match", bunny, "--point", "100", "-k", "50", "--merge-factor", "40", "-o",
             os.path.join(temp, "m.vtp"))
rows = result.stdout.strip().split("\n")[1:]
assert result.returncode == 0 and len(rows) < 50, result.stderr
assert f"{len(rows)} of the 50 candidates" in result.stderr and "--merge-factor" in result.stderr, result.stderr

# bestview: the result on stdout, its 'wrote' lines on stderr with the lps: prefix, none with --quiet.
png = os.path.join(temp, "bestview.png")
result = lps("bestview", bunny, "-o", png, "--size", "64", "--views", "6")
assert result.returncode == 0, result.stderr
assert "U = " in result.stdout and "wrote" not in result.stdout, result.stdout
assert f"lps: wrote {png} (" in result.stderr, result.stderr
quiet = lps("bestview", bunny, "-o", png, "--size", "64", "--views", "6", "--quiet")
assert quiet.returncode == 0 and "wrote" not in quiet.stderr + quiet.stdout, quiet.stderr
print("cli messages ok")
