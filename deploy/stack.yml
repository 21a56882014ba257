# Docker Swarm: what `docker stack deploy` needs on top of docker-compose.yml.
#
#   deploy/build-image      # then the image on every node: docker save | ssh NODE docker load
#   AUP_ACTORS=2 docker stack deploy -c deploy/docker-compose.yml -c deploy/stack.yml aup
#
# Swarm ignores restart: and depends_on:; it restarts by deploy.restart_policy, runs
# deploy.replicas actors (AUP_ACTORS), and numbers each replica's task 1..N ({{.Task.Slot}}), which
# aup-entry turns into the actor slot (a replacement task keeps the slot of the one it
# replaces), so no spares and no slot locks. The token becomes a swarm secret; run.toml stays a
# bind mount, read on the manager node.

x-restart: &restart
  restart_policy:
    condition: on-failure
    delay: 2s

services:
  coordinator:
    # Published on the node that runs it (mode: host; Swarm cannot bind one address): every
    # interface of it, so the token is what keeps others out.
    ports:
      - target: 50051
        published: ${AUP_PORT:-50051}
        protocol: tcp
        mode: host
    deploy:
      <<: *restart
      endpoint_mode: dnsrr
      # The run directory is a local volume, and run.toml a bind mount: keep the coordinator
      # and the learner on the node that holds them (the one that deploys the stack).
      placement:
        constraints: [node.role == manager]
  learner:
    deploy:
      <<: *restart
      endpoint_mode: dnsrr
      placement:
        constraints: [node.role == manager]
  actor:
    environment:
      AUP_TASK_SLOT: "{{.Task.Slot}}"
    deploy:
      <<: *restart
