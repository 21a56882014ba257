# A local aup cluster: one coordinator, one learner, actors (AUP_ACTORS slots, 2 by default;
# actor containers beyond the slot count wait as spares). Start it with `deploy/cluster up`
# (builds the image, makes the token); by hand, once the image and the token exist:
#
#   deploy/build-image                                # the image aup-cluster:dev
#   AUP_ACTORS=4 docker compose -f deploy/docker-compose.yml up -d      # 4 actor containers
#   AUP_ACTORS=4 docker compose -f deploy/docker-compose.yml up -d --scale actor=5  # + a spare
#
# Docker Swarm: `docker stack deploy -c deploy/docker-compose.yml -c deploy/stack.yml aup`.
# Settings (environment or deploy/.env): AUP_ACTORS (actor slots, actors.count), AUP_RUN (the
# run directory's name in the `runs` volume), AUP_CONFIG (the run's TOML), AUP_TOKEN_PATH (the
# token file), AUP_PORT (the host port of the coordinator, on 127.0.0.1), AUP_METRICS_PORT (the
# host port of its Prometheus /metrics, on 127.0.0.1), AUP_IMAGE.
# One image for every role; it has no shell, so health checks exec the binary itself.

x-aup: &aup
  image: ${AUP_IMAGE:-aup-cluster:dev}
  restart: on-failure
  secrets:
    - aup_token
  logging:
    driver: json-file
    options:
      max-size: "20m"
      max-file: "3"

services:
  coordinator:
    <<: *aup
    build:
      context: .
      dockerfile: Dockerfile
    # aup-entry adds --resume when the run directory already holds a run (a restart, or
    # `cluster up` after `cluster down`).
    entrypoint: ["/aup-entry"]
    command: ["coordinator", "--config", "/etc/aup/run.toml", "--actors", "${AUP_ACTORS:-2}"]
    environment:
      AUP_RUN_DIR: /runs/${AUP_RUN:-run}
      AUP_LISTEN: 0.0.0.0:50051
      AUP_TOKEN_FILE: /run/secrets/aup_token
      # Prometheus's /metrics: `curl 127.0.0.1:9090/metrics` on this machine.
      AUP_METRICS_LISTEN: 0.0.0.0:9090
    volumes:
      - runs:/runs
      # The run config (under Swarm too: it is read on the manager, where the coordinator runs).
      - ${AUP_CONFIG:-./run.toml}:/etc/aup/run.toml:ro
    ports:
      # Loopback only: `aup status 127.0.0.1:50051 --token-file deploy/.secrets/token` and
      # stock gRPC clients on this machine, nothing from outside.
      - "127.0.0.1:${AUP_PORT:-50051}:50051"
      - "127.0.0.1:${AUP_METRICS_PORT:-9090}:9090"
    healthcheck:
      test: ["CMD", "/aup", "healthcheck", "127.0.0.1:50051", "--service", "aup.v1.Coordinator"]
      interval: 5s
      timeout: 8s
      retries: 3
      start_period: 5s

  learner:
    <<: *aup
    # --resume: a learner that restarts continues from the newest checkpoint (a fresh run has
    # none, and starts fresh). Checkpoints go to the coordinator's run directory.
    command: ["learner", "--resume"]
    environment:
      AUP_COORDINATOR: coordinator:50051
      AUP_LISTEN: 0.0.0.0:50052
      AUP_ADVERTISE: learner:50052
      AUP_TOKEN_FILE: /run/secrets/aup_token
    volumes:
      - runs:/runs
    # Started after the coordinator; it retries registering while the coordinator comes up.
    # (The list form: `docker stack deploy` takes no conditions.)
    depends_on:
      - coordinator
    # SIGTERM: the learner finishes its update, checkpoints, and exits.
    stop_grace_period: 60s
    healthcheck:
      test: ["CMD", "/aup", "healthcheck", "127.0.0.1:50052", "--service", "aup.v1.Learner"]
      interval: 5s
      timeout: 8s
      retries: 3
      start_period: 10s

  actor:
    <<: *aup
    # aup-entry picks the slot: the first free one of 0..AUP_ACTORS, held by a lock in the
    # `slots` volume for as long as the actor lives.
    entrypoint: ["/aup-entry"]
    command: ["actor"]
    # Containers for a plain `up` (Compose v2, Swarm); `--scale actor=N` wins.
    deploy:
      replicas: ${AUP_ACTORS:-2}
    environment:
      AUP_COORDINATOR: coordinator:50051
      AUP_TOKEN_FILE: /run/secrets/aup_token
      AUP_ACTORS: ${AUP_ACTORS:-2}
      AUP_SLOT_DIR: /slots
    volumes:
      - slots:/slots
    depends_on:
      - learner
    stop_grace_period: 30s
    # Actors serve nothing (no health service to ask); the coordinator's status shows when
    # each was last seen.

secrets:
  aup_token:
    file: ${AUP_TOKEN_PATH:-./.secrets/token}

volumes:
  runs:
  slots:
