# The cluster image: the host-built `aup` binary and the shared libraries `ldd` lists for it,
# at their paths, on an empty root (no registry is needed: `scratch` is built into Docker).
# `deploy/build-image` stages .build/rootfs/ and builds this; it is one image for every role.
FROM scratch
COPY .build/rootfs/ /
COPY --chown=65534:65534 .build/writable/ /runs/
COPY --chown=65534:65534 .build/writable/ /slots/
COPY --chown=65534:65534 .build/writable/ /tmp/
USER 65534:65534
ENV RUST_LOG=info
ENTRYPOINT ["/aup"]
CMD ["--help"]
