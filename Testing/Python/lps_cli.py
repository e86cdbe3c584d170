"""What the command-line tests share: running lps and checking its exit status and its error line."""
import os
import subprocess

LPS = os.environ["LPS_BINARY"]


def run(*args, expect=0):
    """lps ARGS; expect an exit status, or "fail": a non-zero exit with an "lps: error:" line on stderr."""
    result = subprocess.run([LPS, *args], capture_output=True, text=True)
    if expect == "fail":
        assert result.returncode != 0, f"{args} should fail:\n{result.stdout}"
        assert "lps: error:" in result.stderr, f"{args}: no message on stderr:\n{result.stderr}"
    else:
        assert result.returncode == expect, f"{args} exit {result.returncode}:\n{result.stderr}"
    return result
