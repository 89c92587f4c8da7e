# Debian 12 packages only; scripts/install-deps installs them.
find_package(PkgConfig REQUIRED)
# Bullet 3.24, single precision (libbullet-dev). Included as SYSTEM so its headers' warnings
# do not drown ours.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(tomlplusplus REQUIRED)      # libtomlplusplus-dev
find_package(CLI11 REQUIRED)             # libcli11-dev
find_package(nlohmann_json REQUIRED)     # nlohmann-json3-dev
find_package(assimp REQUIRED)           # libassimp-dev: Collada, OBJ, 3DS, glTF meshes
find_package(SQLite3 REQUIRED)           # libsqlite3-dev: lap records (CMake's own FindSQLite3)
find_package(SDL2 REQUIRED)             # libsdl2-dev: controllers, haptics, audio (input/sdl)
