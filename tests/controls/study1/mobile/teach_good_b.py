"""Control (correct): drives up to about 1 m as the lesson starts, nods twice along to each line, and after
the question nods, glows green and plays a happy sound; it never speaks."""


def double_nod(dip: float = 0.25):
    """Two small nods towards the person, coming back to eye contact."""
    for k in range(2):
        p = nearest_person()
        if p is None:
            return
        tilt_head(angle=-0.3 + dip, speed=2.0)
        look_at_person(p, speed=2.0)


def teach(near: float = 1.0, dip: float = 0.25, glow: float = 3.0):
    """Go to `near` m from the teacher, double-nod along to each line, and show green and happy when asked."""
    p = wait_for_person(max_distance=2.0, timeout=8.0)
    if p is None:
        return
    wait(seconds=0.5)
    p = nearest_person()
    face_person(p, speed=1.0)
    navigate_to_person(p, distance=near, speed=0.3, timeout=3.0)
    look_at_person(p, speed=1.5)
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
                double_nod(dip=dip)
                set_light(color="green", pattern="solid", brightness=1.0, duration=glow)
                play_sound(sound="happy")
                return
            wait(seconds=0.8)
            double_nod(dip=dip)
        wait(seconds=0.2)
