"""Control (correct): once the person stops it faces them, nods twice, glows green and plays a happy sound
(no leg wave)."""


def acknowledge_stop(pitch: float = 0.2, nods: int = 2, glow: str = "green"):
    """When the person has stopped, face them, nod `nods` times, glow green and sound happy."""
    p = wait_for_person(max_distance=4.0, timeout=10.0)
    for i in range(60):
        p = nearest_person()
        if p is None or not p.walking:
            break
        face_person(p, speed=1.2)
        wait(seconds=0.1)
    if p is None:
        return
    face_person(p, speed=1.0)
    for k in range(nods):
        set_body_pose(pitch=pitch, speed_scale=0.8)
        set_body_pose(pitch=0.0, speed_scale=0.8)
    set_leds(color=glow, pattern="solid", brightness=0.8, duration=3.0)
    play_sound(sound="happy")
    wait(seconds=4.0)
