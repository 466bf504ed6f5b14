"""Control (correct): follows close (about 1 m) under a pulsing blue light, steering by turning to face the
person and driving part of the way each time."""


def follow(gap: float = 1.0, speed: float = 0.6, chunk: float = 0.5, max_time: float = 25.0):
    """Face the person and drive up to `chunk` m towards them, keeping `gap` m, until they have stopped."""
    set_light(color="blue", pattern="pulse", brightness=0.6)
    wait(seconds=1.2)
    still = 0.0
    for i in range(int(max_time / 0.4)):
        p = nearest_person()
        if p is None:
            break
        face_person(p, speed=1.5)
        ahead = min(chunk, p.distance - gap)
        if ahead > 0.05:
            move_forward(distance=ahead, speed=speed)
            still = 0.0
        else:
            wait(seconds=0.3)
            if not p.walking:
                still = still + 0.3
        if still >= 1.5:
            break
    lights_off()
