def wait_until_stopped(timeout: float = 12.0):
    """Wait for the person to come and stand still within 3 m; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 3.0:
            return p
        wait(seconds=0.1)
    return None


def pose_for_a_photo(moves: int = 12):
    """Strike pose after pose for the camera, never holding one (every frame is blurred)."""
    p = wait_until_stopped(timeout=12.0)
    if p is None:
        return
    set_light(color="pink", pattern="wave", brightness=0.8)
    for i in range(moves):
        pan_head(angle=0.3 if i % 2 == 0 else -0.3, speed=1.0)
        tilt_head(angle=-0.2 if i % 2 == 0 else 0.1, speed=1.0)
    lights_off()
