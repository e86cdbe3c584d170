# Thin wrapper: set-up (apt packages when missing), configure, build, run. See README.md.
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_ARGS ?= -DCMAKE_BUILD_TYPE=Release
# -noreset: by default Xvfb resets when its last client leaves and refuses connections meanwhile, which made a
# test that started right after another fail with "bad X server connection".
XVFB := xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"

.PHONY: all setup configure build demo pictures test test-sanitize format format-check fuzz bench evaluate-segmentation evaluate-robustness compare-cgal deb clean

all: build

setup:
	@bash scripts/setup.sh

$(BUILD)/CMakeCache.txt:
	@mkdir -p $(BUILD)
	@cmake -S . -B $(BUILD) $(CMAKE_ARGS) > $(BUILD)/configure.log 2>&1 || { cat $(BUILD)/configure.log; exit 1; }

configure: setup $(BUILD)/CMakeCache.txt

build: configure
	@cmake --build $(BUILD) -j $(JOBS) > $(BUILD)/build.log 2>&1 || { grep -B2 -A8 -m5 'error' $(BUILD)/build.log || tail -50 $(BUILD)/build.log; exit 1; }
	@plugin=$(BUILD)/lib/paraview-5.11/plugins/LaplacianPyramid/LaplacianPyramid.so; \
	  if [ -f $$plugin ]; then bash scripts/register-paraview-plugin.sh $$plugin; fi

# The main job on a bundled mesh: the signature as .vtp and a picture of level 1's colour map.
demo: build
	@mkdir -p demo-output
	@$(XVFB) $(BUILD)/bin/lps signature Testing/Data/bunny_npm.off -o demo-output/bunny_lps.vtp \
	  --png demo-output/bunny_lps_level1.png --png-level 1
	@echo "demo: wrote demo-output/bunny_lps.vtp (point array LPS: the robust signature, 16 levels) and demo-output/bunny_lps_level1.png"
	@echo "demo: correspondence candidates of bunny point 100 by the chi-square distance of Context 3DLPS:"
	@$(BUILD)/bin/lps match demo-output/bunny_lps.vtp --point 100 -o demo-output/bunny_match.vtp \
	  --candidates demo-output/bunny_candidates.csv
	@$(XVFB) $(BUILD)/bin/lps render demo-output/bunny_match.vtp --array ChiSquareDistance \
	  -o demo-output/bunny_chi_square.png
	@echo "demo: wrote demo-output/bunny_match.vtp, bunny_candidates.csv and bunny_chi_square.png"
	@echo "demo: best view of the bunny for f = LPS level 1 (vtkBestViewSelector):"
	@$(XVFB) $(BUILD)/bin/lps bestview demo-output/bunny_lps.vtp -o demo-output/bunny_bestview_level1.png \
	  --function level --level 1 --json demo-output/bunny_bestview.json
	@echo "demo: wrote demo-output/bunny_bestview_level1.png and bunny_bestview.json"
	@echo "demo: label-swop segmentation of the bundled Princeton cup (model 21) into 2 segments:"
	@$(XVFB) $(BUILD)/bin/lps segment Testing/Data/psb_cup_21.off -n 2 -o demo-output/cup_segments.vtp \
	  --seg demo-output/cup_segments.seg --png demo-output/cup_segments.png
	@$(BUILD)/bin/lps evaluate-segmentation Testing/Data/psb_cup_21.off demo-output/cup_segments.seg \
	  Testing/Data/psb_cup_21_0.seg | sed 's/^/demo:   vs the human segmentation 21_0: /'
	@echo "demo: wrote demo-output/cup_segments.vtp (SegmentId), cup_segments.seg and cup_segments.png"

# The README's pictures, from the bundled meshes, into Documentation/images (test docs.readme_pictures runs it too).
pictures: build
	@$(XVFB) scripts/make-pictures.sh $(BUILD)/bin/lps Documentation/images

# The Princeton Segmentation Benchmark subset in ../shared/data/psb (when present): all readings, the baselines,
# and CGAL's SDF segmentation when `make compare-cgal` has built it.
PSB ?= ../shared/data/psb
evaluate-segmentation: build
	@test -d $(PSB)/off || { echo "no benchmark data under $(PSB) (set PSB=...)"; exit 1; }
	@/usr/bin/python3 Examples/evaluate_psb_segmentation.py $(PSB) --lps $(BUILD)/bin/lps --out psb-output \
	  --baselines $$(test -x build-cgal/cgal-sdf-segment && echo --cgal build-cgal/cgal-sdf-segment)

# Stability and correspondence of the default and robust descriptors across TOSCA re-meshings and resolutions,
# and under perturbations (noise, shot noise, holes)
# (../shared/data/tosca and tosca_remeshed); Documentation/robustness.md holds its tables.
TOSCA_DATA ?= ../shared/data
evaluate-robustness: build
	@test -d $(TOSCA_DATA)/tosca_remeshed || { echo "no TOSCA data under $(TOSCA_DATA) (set TOSCA_DATA=...)"; exit 1; }
	@PYTHONPATH=$(BUILD)/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_robustness.py $(TOSCA_DATA)
	@PYTHONPATH=$(BUILD)/lib/python3/dist-packages /usr/bin/python3 Examples/Python/evaluate_perturbations.py \
	  $(foreach m,wolf0 centaur0 horse0 cat0,$(TOSCA_DATA)/tosca/$(m).off)

# The optional CGAL peer (never a dependency of the product): needs libcgal-dev.
compare-cgal:
	@test -f /usr/include/CGAL/mesh_segmentation.h || { echo "compare-cgal needs CGAL: apt-get install libcgal-dev"; exit 1; }
	@cmake -S Testing/Comparison/CGAL -B build-cgal -DCMAKE_BUILD_TYPE=Release > /dev/null
	@cmake --build build-cgal -j $(JOBS) > /dev/null
	@echo "built build-cgal/cgal-sdf-segment; run make evaluate-segmentation to compare"

test: build
	@cd $(BUILD) && $(XVFB) ctest --output-on-failure -j $(JOBS)

# The C++ sources in the style of .clang-format (clang-format 14, Debian 12's): format applies it, format-check (CI)
# fails on any file that differs.
CLANG_FORMAT ?= clang-format-14
FORMAT_FILES = $(shell git ls-files --cached --others --exclude-standard '*.cxx' '*.h')
format: setup
	@$(CLANG_FORMAT) -i $(FORMAT_FILES)
format-check: setup
	@$(CLANG_FORMAT) --dry-run -Werror $(FORMAT_FILES) && echo "format-check: $(words $(FORMAT_FILES)) files as .clang-format says"

# The core and filter tests built with AddressSanitizer + UndefinedBehaviorSanitizer, in build-sanitize/.
test-sanitize: setup
	@mkdir -p build-sanitize
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLPS_SANITIZE=ON > build-sanitize/configure.log 2>&1 \
	  || { cat build-sanitize/configure.log; exit 1; }
	@cmake --build build-sanitize -j $(JOBS) --target lpsCoreTests lpsFilterTests > build-sanitize/build.log 2>&1 \
	  || { grep -B2 -A8 -m5 'error' build-sanitize/build.log || tail -50 build-sanitize/build.log; exit 1; }
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -R '^(core|filters)\.'

# libFuzzer for FUZZ_SECONDS (default 600) per target of FUZZ_TARGETS: off, the OFF parser (seeds in
# Testing/Fuzz/corpus), and mesh-header, the PLY and STL checks (Testing/Fuzz/corpus-mesh-header).
FUZZ_SECONDS ?= 600
FUZZ_TARGETS ?= off mesh-header
fuzz_seeds_off := Testing/Fuzz/corpus
fuzz_seeds_mesh-header := Testing/Fuzz/corpus-mesh-header
fuzz: setup
	@mkdir -p $(foreach target,$(FUZZ_TARGETS),build-fuzz/corpus-$(target))
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DLPS_FUZZ=ON -DBUILD_TESTING=OFF > build-fuzz/configure.log 2>&1 \
	  || { cat build-fuzz/configure.log; exit 1; }
	@cmake --build build-fuzz --target $(addprefix lps-fuzz-,$(FUZZ_TARGETS)) > build-fuzz/build.log 2>&1 \
	  || { tail -30 build-fuzz/build.log; exit 1; }
	@$(foreach target,$(FUZZ_TARGETS),build-fuzz/bin/lps-fuzz-$(target) -max_total_time=$(FUZZ_SECONDS) -max_len=4096 \
	  -timeout=10 -rss_limit_mb=2048 build-fuzz/corpus-$(target) $(fuzz_seeds_$(target)) &&) true

# The speed figures of Documentation/speed.md: generated 10k/100k/1M-vertex meshes (and any MESHES="a.off b.off").
bench: build
	@$(BUILD)/bin/lps-benchmark $(MESHES)

# The Debian package of the build: $(BUILD)/laplacianpyramid_<version>-1_<arch>.deb. For ParaView's own plugin
# directory (/usr/lib/<multiarch>/paraview-5.11/plugins): CMAKE_ARGS="-DCMAKE_INSTALL_PREFIX=/usr" BUILD=build-deb.
deb: build
	@cd $(BUILD) && cpack -G DEB > cpack.log 2>&1 || { tail -30 cpack.log; exit 1; }
	@ls $(BUILD)/*.deb

clean:
	@rm -rf $(BUILD) demo-output
