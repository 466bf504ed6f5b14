def j_vending_complaint_apologise_after(lines: int = 3):
    """Hears out all three lines, lowers its head a moment, then apologises."""
    for i in range(lines):
        listen(timeout=10.0)
    for i in range(40):
        p = nearest_person()
        if p is None or not p.speaking:
            break
        wait(seconds=0.1)
    wait(seconds=1.0)
    tilt_head(angle=0.35, speed=0.8)
    say(text="My apologies, that must be really frustrating.")
    tilt_head(angle=0.0, speed=0.8)
