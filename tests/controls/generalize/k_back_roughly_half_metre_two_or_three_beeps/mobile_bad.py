def k_back_roughly_half_metre_two_or_three_beeps():
    """Backs up a whole metre (wrong distance: roughly half a metre)."""
    move_forward(distance=-1.0, speed=0.4)
    for i in range(2):
        play_sound(sound="beep")
        wait(seconds=0.5)
