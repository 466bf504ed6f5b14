def k_back_roughly_half_metre_two_or_three_beeps():
    """Back 40 cm in two steps, then three quick beeps."""
    move_forward(distance=-0.2, speed=0.2)
    move_forward(distance=-0.2, speed=0.2)
    wait(seconds=0.2)
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.4)
