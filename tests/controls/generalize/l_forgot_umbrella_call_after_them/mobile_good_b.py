def l_forgot_umbrella_call_after_them():
    """Calls out at once (they are already on their way out), turning its head after them."""
    say(text="Wait, your umbrella is still on the counter!", wait=False)
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=2.0)
