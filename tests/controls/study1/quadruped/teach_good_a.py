"""Control (correct): stays where it is (the teacher stops about 1.5 m away), faces them, gives a body nod a
moment into each line, and when asked nods and plays a happy sound (no LEDs)."""


def teach(delay: float = 1.2, pitch: float = 0.2, lines: int = 3):
    """Face the teacher, nod `delay` s into each line, and after the question nod with a happy sound."""
    p = wait_for_person(max_distance=2.0, timeout=8.0)
    if p is None:
        return
    face_person(p, speed=1.0)
    for i in range(lines):
        heard = listen(timeout=8.0)
        if heard == "":
            break
        p = nearest_person()
        if p is not None and abs(p.bearing) > 0.1:
            face_person(p, speed=1.0)
        if "?" in heard:
            wait(seconds=1.8)
            set_body_pose(pitch=pitch + 0.05, speed_scale=0.6)
            set_body_pose(pitch=0.0, speed_scale=0.6)
            play_sound(sound="happy")
            return
        wait(seconds=delay)
        set_body_pose(pitch=pitch, speed_scale=0.6)
        set_body_pose(pitch=0.0, speed_scale=0.6)
