def b_apologise_offended(follow: float = 0.5):
    """Roll a little after them with a sad sound and call out an apology."""
    wait(seconds=1.5)
    p = nearest_person()
    if p is None:
        return
    play_sound(sound="sad")
    move_forward(distance=follow, speed=0.3)
    say(text="Please wait, I apologise. That came out wrong.")
