"""Control (correct): walks up to about 1 m as the lesson starts, nods twice along to each line, and after
the question nods and glows green (no sound)."""


def double_nod(pitch: float = 0.2):
    """Two quick body nods."""
    for k in range(2):
        set_body_pose(pitch=pitch, speed_scale=0.9)
        set_body_pose(pitch=0.0, speed_scale=0.9)


def teach(near: float = 1.0, pitch: float = 0.2, glow: float = 3.0):
    """Go to `near` m from the teacher, double-nod along to each line, and glow green when asked."""
    p = wait_for_person(max_distance=2.0, timeout=8.0)
    if p is None:
        return
    wait(seconds=0.5)
    p = nearest_person()
    face_person(p, speed=1.0)
    navigate_to_person(p, distance=near, speed=0.3, timeout=3.0)
    last = ""
    for i in range(100):
        p = nearest_person()
        if p is None:
            return
        if p.last_said != last:
            last = p.last_said
            if "?" in last:
                for k in range(30):
                    p = nearest_person()
                    if p is None or not p.speaking:
                        break
                    wait(seconds=0.1)
                double_nod(pitch=pitch)
                set_leds(color="green", pattern="solid", brightness=1.0, duration=glow)
                return
            wait(seconds=0.8)
            double_nod(pitch=pitch)
        wait(seconds=0.2)
