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


def read_vtp(path):
    """The polydata of a .vtp file, read by plain VTK."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def field_value(mesh, name):
    """The first value of a field data array, or None when the mesh has no such array."""
    array = mesh.GetFieldData().GetArray(name)
    return None if array is None else array.GetTuple1(0)
