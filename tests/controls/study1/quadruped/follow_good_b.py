"""Control (correct): follows close (about 1 m) with blue LEDs, steering by turning to face the person and
walking part of the way each time; a small nod when they stop."""


def follow(gap: float = 1.0, speed: float = 0.6, chunk: float = 0.5, max_time: float = 25.0):
    """Face the person and walk up to `chunk` m towards them, keeping `gap` m, until they have stopped."""
    set_leds(color="blue", pattern="solid", brightness=0.5)
    wait(seconds=1.2)
    still = 0.0
    for i in range(int(max_time / 0.4)):
        p = nearest_person()
        if p is None:
            break
        face_person(p, speed=1.2)
        ahead = min(chunk, p.distance - gap)
        if ahead > 0.05:
            walk(distance=ahead, speed=speed)
            still = 0.0
        else:
            wait(seconds=0.3)
            if not p.walking:
                still = still + 0.3
        if still >= 1.5:
            break
    set_body_pose(pitch=0.15, speed_scale=0.6)
    set_body_pose(pitch=0.0, speed_scale=0.6)
    leds_off()
