def k_weekend_story_nods_then_fun():
    """A nod after each thing they say, then 'sounds great' when they are done."""
    for i in range(3):
        listen(timeout=10.0)
        tilt_head(angle=0.25, speed=1.0)
        tilt_head(angle=0.0, speed=1.0)
    for i in range(40):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=0.8)
    say(text="Sounds great, what a lovely weekend.")
