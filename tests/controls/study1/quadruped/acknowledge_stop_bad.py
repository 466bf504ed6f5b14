"""Control (wrong): greets too early, as soon as it notices someone far away, then turns away from them."""


def acknowledge_stop(pitch: float = 0.25, turn: float = -1.2, idle: float = 10.0):
    """Sound happy and nod the moment someone is noticed, then turn away and wait."""
    p = wait_for_person(max_distance=6.0, timeout=10.0)
    play_sound(sound="happy")
    set_body_pose(pitch=pitch, speed_scale=0.8)
    set_body_pose(pitch=0.0, speed_scale=0.8)
    rotate(angle=turn, speed=1.0)
    wait(seconds=idle)
