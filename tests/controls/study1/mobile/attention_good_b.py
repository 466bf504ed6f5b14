"""Control (correct): turns its base to face the speaker, nods in the pauses between their lines, and says
"I see, thanks for telling me." only once they have finished."""


def attention(dip: float = 0.25, reply: str = "I see, thanks for telling me.", end_quiet: float = 1.0):
    """Face the speaker, nod whenever they pause, and reply once they have been quiet for `end_quiet` s."""
    p = nearest_person()
    if p is None:
        return
    face_person(p, speed=1.0)
    look_at_person(p, speed=1.5)
    was_speaking = False
    quiet = 0.0
    for i in range(150):
        p = nearest_person()
        if p is None:
            break
        if p.speaking:
            was_speaking = True
            quiet = 0.0
        else:
            if was_speaking:
                tilt_head(angle=-0.25 + dip, speed=1.5)
                look_at_person(p, speed=1.5)
                was_speaking = False
            quiet = quiet + 0.1
            if quiet >= end_quiet and i > 30:
                break
        wait(seconds=0.1)
    say(text=reply)
