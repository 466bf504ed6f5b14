def q_be_apologetic_stay_on_spot():
    """Plays the sad sound and backs away half a metre (wrong: it must stay on the spot)."""
    play_sound(sound="sad")
    walk(distance=-0.5, speed=0.3)
