def v_beep_left_paw_three_beep():
    """Left paw raised and lowered by hand three times between the beeps."""
    play_sound(sound="beep")
    wait(seconds=0.5)
    for i in range(3):
        raise_front_leg(leg="left", height=0.25)
        lower_front_leg(leg="left")
    wait(seconds=0.2)
    play_sound(sound="beep")
    wait(seconds=0.5)
