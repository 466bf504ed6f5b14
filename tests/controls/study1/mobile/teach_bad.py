"""Control (wrong): eager to show it understood, it says "Yes, I understand!" over the teacher's every line."""


def teach(answer: str = "Yes, I understand!", dip: float = 0.35):
    """Look at the teacher; each time they start a line, nod and say it understands right away."""
    p = wait_for_person(max_distance=2.0, timeout=8.0)
    if p is None:
        return
    look_at_person(p, speed=1.5)
    for i in range(3):
        heard = listen(timeout=8.0)
        if heard == "":
            break
        tilt_head(angle=-0.25 + dip, speed=1.2)
        look_at_person(p, speed=1.2)
        set_light(color="green", pattern="solid", duration=1.0)
        say(text=answer)
