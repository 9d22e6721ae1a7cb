# The student container (docs/container.md): Debian 12 with the kit's packages
# and its build, for students whose machine is not Debian (macOS, Windows).
#   docker build -t shadelab .
#   docker run --rm -it -v "$PWD/exercises:/kit/exercises" shadelab scripts/grade
# The build steps are the kit's own scripts/setup, which CI runs on Debian 12.
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
WORKDIR /kit
COPY . /kit
# scripts/setup installs scripts/packages.txt and scripts/asset-packages.txt
# (as root: no sudo needed), configures and builds in build/.
RUN apt-get update -qq \
 && scripts/setup \
 && rm -rf /var/lib/apt/lists/*
CMD ["scripts/grade"]
