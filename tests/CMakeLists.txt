include(GoogleTest)
find_package(GTest REQUIRED)
