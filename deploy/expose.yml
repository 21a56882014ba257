# Opens the cluster to actors on other machines (`deploy/cluster up --expose IP`, or
# `-f deploy/docker-compose.yml -f deploy/expose.yml` with AUP_EXPOSE=IP): the coordinator and
# the learner are published on IP (an address of this machine that the other machines reach),
# and the learner tells every actor, local or not, to reach it there. Every RPC still needs the
# token.
services:
  coordinator:
    ports:
      - "${AUP_EXPOSE:?set AUP_EXPOSE to this machine's address}:${AUP_EXPOSE_PORT:-50051}:50051"
  learner:
    environment:
      AUP_ADVERTISE: ${AUP_EXPOSE}:${AUP_LEARNER_PORT:-50052}
    ports:
      - "${AUP_EXPOSE}:${AUP_LEARNER_PORT:-50052}:50052"
