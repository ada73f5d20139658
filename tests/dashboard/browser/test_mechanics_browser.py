"""The Tread mechanics tab solves the finite-strain model with friction through the job runner, in a browser."""

from playwright.sync_api import expect


def test_choosing_the_finite_strain_model_with_friction_solves_it(app):
    app.tab("Tread mechanics")
    app.page.get_by_text("Rib factor").first.wait_for(timeout=120_000)  # the first show solves the linear model
    expect(app.page.get_by_text("Static model: linear").first).to_be_visible()
    app.page.locator(".w-mechanics-model select").first.select_option("finite-strain")
    app.set_number("w-mechanics-friction", 0.6)
    app.set_number("w-mechanics-compression", 0.05)
    app.page.locator("#main .card-header").filter(has_text="Advanced").first.click()
    app.set_number("w-mechanics-element_size", 1.016)  # [mm]: the coarse mesh of the tests
    app.set_number("w-mechanics-steps", 32)
    app.page.wait_for_timeout(500)
    app.page.get_by_role("button", name="Solve").click()
    expect(app.page.get_by_text("Static model: finite strain, μ = 0.6, 5 % compression").first).to_be_visible(
        timeout=180_000)
    assert app.console_errors == []
    assert "Traceback" not in app.page.content()
