"""How lps puts a .vtp file in place: an existing regular file is replaced whole (its permissions kept, no temporary
file left behind), a write that fails leaves the old file as it was, and a symlink or a second hard link is written
through, in place."""
import os
import resource
import signal
import stat
import subprocess

from lps_cli import run

lps = os.environ["LPS_BINARY"]
data = os.environ["LPS_TEST_DATA"]
temp = os.path.join(os.environ["LPS_TEST_TEMP"], "output_files")
os.makedirs(temp, exist_ok=True)
for name in os.listdir(temp):
    os.remove(os.path.join(temp, name))
bunny = os.path.join(data, "bunny_npm.off")
wolf = os.path.join(data, "wolf0.off")


def content(path):
    with open(path, "rb") as f:
        return f.read()


def leftovers():
    return [name for name in os.listdir(temp) if ".lps-" in name]


# A new file gets the usual permissions (0666 less the umask); an existing one keeps its own.
out = os.path.join(temp, "out.vtp")
run("signature", bunny, "-o", out, "--quiet")
mask = os.umask(0)
os.umask(mask)
assert stat.S_IMODE(os.stat(out).st_mode) == 0o666 & ~mask, oct(os.stat(out).st_mode)
first = content(out)
os.chmod(out, 0o640)
run("signature", wolf, "-o", out, "--quiet")
assert stat.S_IMODE(os.stat(out).st_mode) == 0o640
assert content(out) != first and content(out).startswith(b"<?xml")
assert leftovers() == [], leftovers()

# A write that fails (the file size limit, as a full disk would) exits 1 and leaves the old file whole.
before = content(out)


def files_of_at_most(size):
    """A preexec_fn: the child's files limited to size bytes, as a full disk would limit them."""
    def limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # the write then fails with EFBIG instead of killing lps
        resource.setrlimit(resource.RLIMIT_FSIZE, (size, size))
    return limit


result = subprocess.run([lps, "signature", bunny, "-o", out, "--quiet"], capture_output=True, text=True,
                        preexec_fn=files_of_at_most(200000), timeout=120)
assert result.returncode == 1 and "lps: error: cannot write" in result.stderr, (result.returncode, result.stderr)
assert content(out) == before
assert leftovers() == [], leftovers()

# A file we may not write is not replaced behind its permissions: lps says it cannot write it (root may write
# anything, so this part runs for other users only).
if os.geteuid() != 0:
    os.chmod(out, 0o444)
    run("signature", bunny, "-o", out, "--quiet", expect="fail")
    assert content(out) == before and stat.S_IMODE(os.stat(out).st_mode) == 0o444
    os.chmod(out, 0o640)

# Through a symlink and beside a second hard link: written in place, both names see the new file.
target = os.path.join(temp, "target.vtp")
link = os.path.join(temp, "link.vtp")
with open(target, "w") as f:
    f.write("old")
os.symlink(target, link)
run("signature", bunny, "-o", link, "--quiet")
assert os.path.islink(link) and content(target).startswith(b"<?xml")
twin = os.path.join(temp, "twin.vtp")
os.link(target, twin)
run("signature", wolf, "-o", target, "--quiet")
assert os.stat(target).st_ino == os.stat(twin).st_ino and content(twin) == content(target)
assert leftovers() == [], leftovers()

# A large file goes to disk with direct I/O where the disk takes it fast (LPS_DIRECT_WRITE=1 or 0 forces either
# way): the same bytes each way, and a direct write that fails leaves the old file whole too.
cup = os.path.join(data, "psb_cup_21.off")


def context_of(path, mode, preexec_fn=None):
    env = {k: v for k, v in os.environ.items() if k != "LPS_DIRECT_WRITE"}
    if mode is not None:
        env["LPS_DIRECT_WRITE"] = mode
    return subprocess.run([lps, "context", cup, "--robust", "-o", path, "--quiet"], env=env, capture_output=True,
                          text=True, preexec_fn=preexec_fn, timeout=300)


written = {}
for mode in ("0", "1", None):
    path = os.path.join(temp, "direct-%s.vtp" % mode)
    result = context_of(path, mode)
    assert result.returncode == 0, result.stderr
    written[mode] = content(path)
assert len(written["1"]) > 3 * (4 << 20), len(written["1"])  # several whole 4 MiB buffers
assert written["0"] == written["1"] == written[None]


old = os.path.join(temp, "direct-1.vtp")
result = context_of(old, "1", files_of_at_most(10 << 20))
assert result.returncode == 1 and "lps: error: cannot write" in result.stderr, (result.returncode, result.stderr)
assert content(old) == written["1"]
assert leftovers() == [], leftovers()
print("cli output files ok")
