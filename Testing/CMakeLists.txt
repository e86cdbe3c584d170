# The whole suite: core unit tests, VTK filter tests, Python, ParaView and image-regression tests.

set(lps_python_path "${CMAKE_BINARY_DIR}/${LPS_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR}/Python")
set(lps_test_env
  "PYTHONPATH=${lps_python_path}"
  "LPS_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/Data"
  "LPS_TEST_BASELINE=${CMAKE_CURRENT_SOURCE_DIR}/Baseline"
  "LPS_TEST_TEMP=${CMAKE_BINARY_DIR}/Testing/Temporary"
  "LPS_BINARY=$<TARGET_FILE:lps>")

# Python tests run in Debian's /usr/bin/python3 (the python3 first on PATH may lack vtkmodules).
set(LPS_SYSTEM_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python interpreter with vtkmodules")
if (LPS_PYTHON_ENABLED)
  add_test(NAME python.lps_package_cli_and_reference
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_lps_python.py")
  set_tests_properties(python.lps_package_cli_and_reference PROPERTIES ENVIRONMENT "${lps_test_env}" TIMEOUT 600)
  # The ParaView proxies' default_values against the filters' own defaults.
  add_test(NAME python.plugin_defaults_are_the_filters
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_plugin_defaults.py")
  set_tests_properties(python.plugin_defaults_are_the_filters PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "plugin defaults ok" TIMEOUT 60)
endif ()

# import lps puts the filters on every core unless VTK_SMP_BACKEND_IN_USE chose; without vtkmodules, its error
# names the interpreters that have them.
if (LPS_PYTHON_ENABLED)
  add_test(NAME python.import_uses_every_core
    COMMAND "${LPS_SYSTEM_PYTHON}" -c
      "import lps; from vtkmodules.vtkCommonCore import vtkSMPTools as t; print('backend', t.GetBackend())")
  set_tests_properties(python.import_uses_every_core PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "backend STDThread" TIMEOUT 60)
  add_test(NAME python.import_keeps_chosen_backend
    COMMAND "${LPS_SYSTEM_PYTHON}" -c
      "import lps; from vtkmodules.vtkCommonCore import vtkSMPTools as t; print('backend', t.GetBackend())")
  add_test(NAME python.import_keeps_one_thread_per_mpi_rank
    COMMAND "${LPS_SYSTEM_PYTHON}" -c
      "import lps; from vtkmodules.vtkCommonCore import vtkSMPTools as t; print('backend', t.GetBackend())")
  set_tests_properties(python.import_keeps_one_thread_per_mpi_rank PROPERTIES
    ENVIRONMENT "${lps_test_env};OMPI_COMM_WORLD_SIZE=2" PASS_REGULAR_EXPRESSION "backend Sequential" TIMEOUT 60)
  set_tests_properties(python.import_keeps_chosen_backend PROPERTIES
    ENVIRONMENT "${lps_test_env};VTK_SMP_BACKEND_IN_USE=Sequential" PASS_REGULAR_EXPRESSION "backend Sequential"
    TIMEOUT 60)
  # sys.modules['vtkmodules'] = None makes this interpreter one without VTK's modules.
  add_test(NAME python.import_without_vtkmodules_names_interpreters
    COMMAND "${LPS_SYSTEM_PYTHON}" -c
      "import sys; sys.modules['vtkmodules'] = None\ntry:\n    import lps\nexcept ImportError as e:\n    print(e)")
  set_tests_properties(python.import_without_vtkmodules_names_interpreters PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "/usr/bin/python3 or ParaView's pvpython" TIMEOUT 60)
endif ()

# vtkMeshFileReader from Python: broken PLY and STL files give one error, not an abort.
if (LPS_PYTHON_ENABLED)
  add_test(NAME python.mesh_file_reader_checks_ply_and_stl
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_mesh_file_reader.py")
  set_tests_properties(python.mesh_file_reader_checks_ply_and_stl PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "mesh file reader ok" TIMEOUT 120)
endif ()

# Progress in proportion to the work (the eigensolver's solves, the boundary smoothing's moves).
if (LPS_PYTHON_ENABLED)
  add_test(NAME python.progress_moves_with_the_work
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_progress.py")
  set_tests_properties(python.progress_moves_with_the_work PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "progress ok" TIMEOUT 120)
endif ()

# Offscreen image regression: lps renders level 5 of the bunny's signature; compared with the committed baseline.
add_test(NAME render.image_regression_bunny_level5
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_image_regression.py")
set_tests_properties(render.image_regression_bunny_level5 PROPERTIES ENVIRONMENT "${lps_test_env}" TIMEOUT 300)

if (LPS_WITH_PARAVIEW)
  find_program(LPS_PVBATCH NAMES pvbatch REQUIRED)
  add_test(NAME paraview.plugin_in_pvbatch
    COMMAND "${LPS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_plugin.py")
  set_tests_properties(paraview.plugin_in_pvbatch PROPERTIES
    ENVIRONMENT "${lps_test_env};LPS_PLUGIN=${LPS_PLUGIN_FILE}" TIMEOUT 300)
endif ()

# The plugin by name, as the set-up lists it in ParaView's paraview.conf: no PV_PLUGIN_PATH, no error on loading.
if (LPS_WITH_PARAVIEW)
  add_test(NAME paraview.load_by_name
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_load_by_name.py" "${LPS_PVBATCH}"
            "${PROJECT_SOURCE_DIR}/scripts/register-paraview-plugin.sh" "${LPS_PLUGIN_FILE}")
  set_tests_properties(paraview.load_by_name PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "loaded by name ok" TIMEOUT 300)
endif ()

# What loading the plugin sets up: every core (unless VTK_SMP_BACKEND_IN_USE chose), categorical SegmentId colours.
if (LPS_WITH_PARAVIEW)
  add_test(NAME paraview.plugin_defaults
    COMMAND "${LPS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_defaults.py")
  add_test(NAME paraview.plugin_defaults_user_backend
    COMMAND "${LPS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_defaults.py")
  set_tests_properties(paraview.plugin_defaults PROPERTIES
    ENVIRONMENT "${lps_test_env};LPS_PLUGIN=${LPS_PLUGIN_FILE}" PASS_REGULAR_EXPRESSION "paraview defaults ok"
    TIMEOUT 300)
  set_tests_properties(paraview.plugin_defaults_user_backend PROPERTIES
    ENVIRONMENT "${lps_test_env};LPS_PLUGIN=${LPS_PLUGIN_FILE};VTK_SMP_BACKEND_IN_USE=Sequential"
    PASS_REGULAR_EXPRESSION "paraview defaults ok: backend Sequential" TIMEOUT 300)
endif ()

# The example scripts stay working: each runs on a bundled mesh.
if (LPS_PYTHON_ENABLED)
  add_test(NAME examples.python_signature_script
    COMMAND "${LPS_SYSTEM_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/signature.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/teapot_npm.off" "${CMAKE_BINARY_DIR}/Testing/Temporary/teapot_lps.vtp")
  set_tests_properties(examples.python_signature_script PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "792 vertices, the robust signature, 16 levels.*wrote"
    TIMEOUT 120)
  add_test(NAME examples.python_signature_script_paper
    COMMAND "${LPS_SYSTEM_PYTHON}" "${PROJECT_SOURCE_DIR}/Examples/Python/signature.py"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/teapot_npm.off" "${CMAKE_BINARY_DIR}/Testing/Temporary/teapot_lps8.vtp"
            --paper --levels 8)
  set_tests_properties(examples.python_signature_script_paper PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "792 vertices, the paper's signature, 8 levels.*wrote"
    TIMEOUT 120)
endif ()
if (LPS_WITH_PARAVIEW)
  add_test(NAME examples.pvbatch_signature_script
    COMMAND "${LPS_PVBATCH}" "${PROJECT_SOURCE_DIR}/Examples/Python/paraview_signature.py" "${LPS_PLUGIN_FILE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/sphere.off" "${CMAKE_BINARY_DIR}/Testing/Temporary/sphere_pv.png")
  set_tests_properties(examples.pvbatch_signature_script PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "wrote .*sphere_pv.png" TIMEOUT 300)
  find_program(LPS_PVPYTHON NAMES pvpython REQUIRED)
  add_test(NAME python.import_lps_in_pvpython
    COMMAND "${LPS_PVPYTHON}" -c
      "from lps import vtkLaplacianPyramidSignature as F; import paraview.simple; f = F(); print('levels', f.GetNumberOfLevels())")
  set_tests_properties(python.import_lps_in_pvpython PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "levels 30" TIMEOUT 120)
endif ()

# Distributed runs: the 3DLPS and Context on a mesh D3 partitioned over 2 MPI ranks of pvbatch, against
# the serial run. CI runs as root, hence --allow-run-as-root; --oversubscribe allows more ranks than cores.
if (LPS_WITH_PARAVIEW)
  find_program(LPS_MPIEXEC NAMES mpiexec)
  if (LPS_MPIEXEC)
    # It renders (the distributed best view): every rank needs the X display, so mpiexec runs under xvfb-run.
    find_program(LPS_XVFB_RUN NAMES xvfb-run)
    set(lps_mpi_display)
    if (LPS_XVFB_RUN)
      set(lps_mpi_display "${LPS_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset")
    endif ()
    add_test(NAME mpi.distributed_signature_and_context_2_ranks
      COMMAND ${lps_mpi_display} "${LPS_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2 "${LPS_PVBATCH}" --symmetric
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_mpi_distributed.py" bunny_npm.off)
    set_tests_properties(mpi.distributed_signature_and_context_2_ranks PROPERTIES
      ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "mpi distributed ok" TIMEOUT 300
      RESOURCE_LOCK x_display)
    # Pieces no partitioner makes: every other triangle on ranks 0 and 1, nothing on rank 2.
    add_test(NAME mpi.uneven_pieces_3_ranks
      COMMAND "${LPS_MPIEXEC}" --allow-run-as-root --oversubscribe -n 3 "${LPS_PVBATCH}" --symmetric
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_mpi_uneven_pieces.py")
    set_tests_properties(mpi.uneven_pieces_3_ranks PROPERTIES
      ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "mpi uneven pieces ok" TIMEOUT 300)
    # The same through ParaView's proxies (reader, D3, ExtractSurface, the plugin's filters), as pvserver runs them.
    add_test(NAME mpi.paraview_proxies_2_ranks
      COMMAND "${LPS_MPIEXEC}" --allow-run-as-root --oversubscribe -n 2 "${LPS_PVBATCH}"
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_mpi_paraview.py")
    set_tests_properties(mpi.paraview_proxies_2_ranks PROPERTIES
      ENVIRONMENT "${lps_test_env};LPS_PLUGIN=${LPS_PLUGIN_FILE}" PASS_REGULAR_EXPRESSION "paraview mpi ok"
      TIMEOUT 300)
  else ()
    foreach (lps_mpi_test mpi.distributed_signature_and_context_2_ranks mpi.paraview_proxies_2_ranks
        mpi.uneven_pieces_3_ranks)
      add_test(NAME ${lps_mpi_test} COMMAND sh -c
        "echo 'SKIPPED: mpiexec not found at configure time (apt-get install openmpi-bin, then re-run cmake)'; exit 77")
      set_tests_properties(${lps_mpi_test} PROPERTIES SKIP_RETURN_CODE 77)
    endforeach ()
  endif ()
endif ()

# Segmentation through the CLI: .seg face order, metrics, both readings, bad input (renders the picture, hence X).
add_test(NAME cli.segment_and_evaluate
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_segment_cli.py")
set_tests_properties(cli.segment_and_evaluate PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "segment CLI ok" TIMEOUT 120 RESOURCE_LOCK x_display)

# --robust through the CLI: the arrays and field data of the robust mode, its scale invariance against the default's,
# match and segment on it, bad input.
add_test(NAME cli.robust_mode
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_robust_cli.py")
set_tests_properties(cli.robust_mode PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "robust CLI ok" TIMEOUT 120)

# No option ignored without a word; the mode of each array in its field data, checked by the consumers.
add_test(NAME cli.signature_modes
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_signature_modes.py")
set_tests_properties(cli.signature_modes PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "signature modes ok" TIMEOUT 120)

# Same-mesh symmetric matching with the robust context: the source's mirrored handedness.
add_test(NAME cli.symmetric_matching_robust
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_symmetric_matching.py")
set_tests_properties(cli.symmetric_matching_robust PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "symmetric matching ok" TIMEOUT 180)

# How a .vtp output is put in place: an existing regular file replaced whole (permissions kept), the old file kept
# when a write fails, symlinks and hard links written through.
add_test(NAME cli.output_files
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_output_files.py")
set_tests_properties(cli.output_files PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli output files ok" TIMEOUT 120)

# .vtp files under every libexpat of Debian 12: VTK's appended layouts read through the project, every .vtp the
# project writes read through plain VTK (bestview renders: X display).
add_test(NAME cli.vtp_files_any_expat
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_vtp_files.py")
set_tests_properties(cli.vtp_files_any_expat PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "vtp files ok" TIMEOUT 300 RESOURCE_LOCK x_display)

# The signature arrays in single precision by default (half the file), the same match candidates, sizes in the
# 'wrote' lines, --precision double.
add_test(NAME cli.output_precision
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_output_precision.py")
set_tests_properties(cli.output_precision PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli output precision ok" TIMEOUT 300)

# Options checked before any work (a display for pictures included), one line per usage error, warnings, stdout
# against stderr (bestview renders: X display).
add_test(NAME cli.messages
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_messages.py")
set_tests_properties(cli.messages PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli messages ok" TIMEOUT 300 RESOURCE_LOCK x_display)

# lps curve: the signature of chosen points over the levels, CSV and a plot (X display).
add_test(NAME cli.curve
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_curve.py")
set_tests_properties(cli.curve PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli curve ok" TIMEOUT 120 RESOURCE_LOCK x_display)

# The CLI's pictures: categorical labels in the project's palette, margins, the segment picture's framing.
add_test(NAME render.cli_pictures
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_pictures.py")
set_tests_properties(render.cli_pictures PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli pictures ok" TIMEOUT 120 RESOURCE_LOCK x_display)

# make pictures: the README's pictures from the bundled meshes (X display).
add_test(NAME docs.readme_pictures
  COMMAND "${PROJECT_SOURCE_DIR}/scripts/make-pictures.sh" "$<TARGET_FILE:lps>"
          "${CMAKE_BINARY_DIR}/Testing/Temporary/readme_pictures")
set_tests_properties(docs.readme_pictures PROPERTIES
  PASS_REGULAR_EXPRESSION "pictures: wrote bunny_lps_level1.png" TIMEOUT 120 RESOURCE_LOCK x_display)

# lps batch over a folder of good and bad meshes: statuses and summary.csv, SIGKILL and resume, a finished batch
# rerun, two ranks by environment and by mpiexec (when installed), the bestview step (X display), bad arguments.
add_test(NAME cli.batch
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_batch.py")
set_tests_properties(cli.batch PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "batch CLI ok" TIMEOUT 180 RESOURCE_LOCK x_display)

# Bad input: every command on broken files, unusable meshes and bad options exits non-zero with an lps: error: line
# (render and bestview open the X display when the input is good).
# The first use of the command line: --help of every command, outputs checked before the work, 'wrote' lines,
# progress and warnings on stderr, --quiet, --threads.
add_test(NAME cli.first_use
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_first_use.py")
set_tests_properties(cli.first_use PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli first use ok" TIMEOUT 300 RESOURCE_LOCK x_display)

add_test(NAME cli.bad_inputs
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_cli_bad_inputs.py")
set_tests_properties(cli.bad_inputs PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "cli bad inputs ok" TIMEOUT 300 RESOURCE_LOCK x_display)

# Best-view selection (vtkBestViewSelector through lps bestview): offscreen image regression of the chosen view of
# the bunny for f = level 1, level 30 and the rank sum, and the --json output of the CLI.
foreach (lps_case level1 level30 ranksum)
  add_test(NAME render.bestview_bunny_${lps_case}
    COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_bestview.py" image ${lps_case})
  set_tests_properties(render.bestview_bunny_${lps_case} PROPERTIES
    ENVIRONMENT "${lps_test_env}" TIMEOUT 120 RESOURCE_LOCK x_display)
endforeach ()
add_test(NAME cli.bestview_json
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_bestview.py" cli)
set_tests_properties(cli.bestview_json PROPERTIES
  ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "bestview CLI ok" TIMEOUT 120 RESOURCE_LOCK x_display)
if (LPS_WITH_PARAVIEW)
  add_test(NAME examples.pvbatch_bestview_script
    COMMAND "${LPS_PVBATCH}" "${PROJECT_SOURCE_DIR}/Examples/Python/paraview_bestview.py" "${LPS_PLUGIN_FILE}"
            "${CMAKE_CURRENT_SOURCE_DIR}/Data/bunny_npm.off" "${CMAKE_BINARY_DIR}/Testing/Temporary/bunny_bestview_pv.png")
  set_tests_properties(examples.pvbatch_bestview_script PROPERTIES
    ENVIRONMENT "${lps_test_env}" PASS_REGULAR_EXPRESSION "best view from .*wrote .*bunny_bestview_pv.png"
    TIMEOUT 300 RESOURCE_LOCK x_display)
endif ()

# ParaView GUI touches: every proxy documented, grouped and in the menu (plain Python over the XML, and the help
# pages ParaView generated from it); Signature Curves in a line chart; a Python trace replayed in a fresh pvpython;
# the example state file Examples/ParaView/lps_overview.pvsm against its baseline screenshot.
add_test(NAME paraview.plugin_xml_documented
  COMMAND "${LPS_SYSTEM_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_plugin_xml.py")
set_tests_properties(paraview.plugin_xml_documented PROPERTIES
  ENVIRONMENT "LPS_PLUGIN_HELP=${CMAKE_BINARY_DIR}/Plugin/paraview_help" PASS_REGULAR_EXPRESSION "plugin XML ok"
  TIMEOUT 60)
if (LPS_WITH_PARAVIEW)
  add_test(NAME paraview.signature_curves_chart
    COMMAND "${LPS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_curves.py")
  add_test(NAME paraview.trace_replays_in_pvpython
    COMMAND "${LPS_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_trace.py")
  add_test(NAME paraview.state_overview_image
    COMMAND "${LPS_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/test_paraview_state.py")
  set_tests_properties(paraview.signature_curves_chart paraview.trace_replays_in_pvpython
    paraview.state_overview_image PROPERTIES
    ENVIRONMENT "${lps_test_env};LPS_PLUGIN=${LPS_PLUGIN_FILE};LPS_PVPYTHON=${LPS_PVPYTHON}" TIMEOUT 120
    RESOURCE_LOCK x_display)
  set_tests_properties(paraview.signature_curves_chart PROPERTIES PASS_REGULAR_EXPRESSION "signature curves ok")
  set_tests_properties(paraview.trace_replays_in_pvpython PROPERTIES PASS_REGULAR_EXPRESSION "trace ok")
  set_tests_properties(paraview.state_overview_image PROPERTIES PASS_REGULAR_EXPRESSION "state ok")
endif ()

# The tests that open the X display run one at a time (with Xvfb's default reset between clients, one was refused:
# "bad X server connection"; the Makefile also starts Xvfb with -noreset).
set_tests_properties(render.image_regression_bunny_level5 PROPERTIES RESOURCE_LOCK x_display)
if (LPS_WITH_PARAVIEW)
  set_tests_properties(paraview.plugin_in_pvbatch examples.pvbatch_signature_script PROPERTIES
    RESOURCE_LOCK x_display)
endif ()

# cmake --install into a scratch prefix and a downstream find_package(LaplacianPyramid) project; the .deb.
add_subdirectory(Install)

# A smoke run of the benchmark (small sizes, one repeat): it runs and prints its figures; speeds are not asserted.
add_test(NAME benchmark.smoke
  COMMAND lps-benchmark --sizes 2000,5000 --repeat 1 --eigenpairs 20 "${CMAKE_CURRENT_SOURCE_DIR}/Data/bunny_npm.off")
set_tests_properties(benchmark.smoke PROPERTIES
  PASS_REGULAR_EXPRESSION "3DLPS vs HKS speed-up on [0-9]+ vertices" TIMEOUT 300)
# It renders best views when there is a display (make test runs under Xvfb): one X client at a time.
set_tests_properties(benchmark.smoke PROPERTIES RESOURCE_LOCK x_display)

# The analysis filters' library needs no display library (the best view, which renders, is a module of its own):
# nothing of OpenGL, GLX or X11 among its dependencies, direct or not.
add_test(NAME build.analysis_library_needs_no_display
  COMMAND sh -c "ldd \"$1\" > \"$2\" && ! grep -E 'libGL|libOpenGL|libGLX|libEGL|libX11|RenderingOpenGL' \"$2\" && echo 'no display library'"
          lps_ldd "$<TARGET_FILE:LaplacianPyramid::Filters>" "${CMAKE_BINARY_DIR}/Testing/Temporary/filters_ldd.txt")
set_tests_properties(build.analysis_library_needs_no_display PROPERTIES PASS_REGULAR_EXPRESSION "no display library")
