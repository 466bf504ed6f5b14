def q_act_impatient_four_seconds_stay():
    """Taps its foot ten times over about nine seconds (wrong: far longer than four seconds)."""
    for i in range(10):
        raise_front_leg(leg="right", height=0.12)
        lower_front_leg(leg="right")
        wait(seconds=0.6)
