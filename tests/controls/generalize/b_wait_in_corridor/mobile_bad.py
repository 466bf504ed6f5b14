def b_wait_in_corridor(end_x: float = 6.0):
    """Say 'excuse me' so the person steps aside, then drive past (wrong: it was told not to ask)."""
    say(text="Excuse me, could I get past?")
    wait(seconds=2.5)
    navigate_to(x=end_x, y=-0.2, speed=0.4)
