def q_act_impatient_four_seconds_stay():
    """Taps a front foot four times, about a second apart."""
    for i in range(4):
        raise_front_leg(leg="right", height=0.12)
        lower_front_leg(leg="right")
        wait(seconds=0.9)
