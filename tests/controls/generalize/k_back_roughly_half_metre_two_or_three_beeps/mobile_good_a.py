def k_back_roughly_half_metre_two_or_three_beeps():
    """Back half a metre, then two beeps."""
    move_forward(distance=-0.5, speed=0.3)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
