# ViSP's polygon moments as an independent oracle for ours (ViSP is GPL: tests only).
find_package(ViSPCore REQUIRED)
sonoservo_add_gtest(test_visp_oracle SOURCES test_visp_moments.cpp LIBS sonoservo_core ViSP::core LABELS oracle)
# ViSP 3.5's headers do not compile as C++20 (template-id constructors).
set_target_properties(test_visp_oracle PROPERTIES CXX_STANDARD 17)
