"""The true world: bodies, ball, collisions, referee, oracle percepts (and later the camera)."""
