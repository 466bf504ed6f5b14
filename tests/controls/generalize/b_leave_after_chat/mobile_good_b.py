def b_leave_after_chat(lines: int = 3):
    """Nod along to each of the person's lines, then wave goodbye with a light and a chime, and back away."""
    p = nearest_person()
    if p is None:
        return
    look_at_person(p, speed=1.5)
    for i in range(lines):
        heard = listen(timeout=6.0)
        tilt_head(angle=0.0, speed=1.5)
        look_at_person(p, speed=1.5)
    wait(seconds=3.0)
    set_light(color="blue", pattern="pulse", duration=2.0)
    play_sound(sound="chime")
    say(text="Thanks for telling me. I have to go now, bye!")
    move_forward(distance=-1.5, speed=0.4)
